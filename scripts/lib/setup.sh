# Shared set-up for the project's scripts: install what is missing, configure, build.
# Sourced, not run. Every step is idempotent, so a second run costs seconds.

# The Debian packages the host build and its tests need.
HOST_PACKAGES=(cmake g++ make libgtest-dev libgmock-dev libbenchmark-dev gnuplot-nox)

log() { printf '==> %s\n' "$*" >&2; }

# Installs the named Debian packages that are not installed yet.
ensure_packages() {
    local missing=()
    local pkg
    for pkg in "$@"; do
        dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q 'install ok installed' || missing+=("$pkg")
    done
    [ ${#missing[@]} -eq 0 ] && return 0
    log "installing ${missing[*]}"
    local sudo=()
    if [ "$(id -u)" -ne 0 ]; then
        if command -v sudo >/dev/null 2>&1; then
            sudo=(sudo)
        else
            echo "error: missing packages ${missing[*]} and not root; install them and run again" >&2
            return 1
        fi
    fi
    export DEBIAN_FRONTEND=noninteractive
    "${sudo[@]}" apt-get update -qq
    "${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}

# Configures and builds one CMake preset (host, host-sanitize, ...).
build_preset() {
    local preset=$1
    log "configuring and building preset '$preset'"
    cmake --preset "$preset" >/dev/null
    cmake --build --preset "$preset" -j "$(nproc)"
}
