# Shared set-up for the project's scripts: install what is missing, configure, build.
# Sourced, not run. Every step is idempotent, so a second run costs seconds.

# The Debian packages the host build and its tests need.
# pkg-config and libfftw3-dev: ISO 8608 roads by inverse FFT; python3-distributed:
# Dask, for scripts/map-cluster and its tests (Debian's /usr/bin/python3).
HOST_PACKAGES=(cmake g++ make pkg-config libfftw3-dev libgtest-dev libgmock-dev libbenchmark-dev gnuplot-nox
    clang-format git time python3-distributed)

# The ECU images: the cross compiler with newlib, QEMU to run them, and Python
# for the footprint and stack-usage reports (scripts/lib/*.py).
TARGET_PACKAGES=(gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib qemu-system-arm python3)

# The static analysis of core/ and platform/ (scripts/lib/static_analysis.sh).
ANALYSIS_PACKAGES=(clang-tidy cppcheck)

# The libFuzzer targets need clang and its runtime.
FUZZ_PACKAGES=(clang libclang-rt-14-dev)

# Each step with the minutes and seconds since the script started, so a slow step shows.
log() { printf '==> [%d:%02d] %s\n' $((SECONDS / 60)) $((SECONDS % 60)) "$*" >&2; }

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

# The seed folders of a fuzz target (the project's sample and regression files).
fuzz_seeds() {
    case "$1" in
        fuzz_road_csv) echo tests/data/roads data/roads ;;
        fuzz_param_file) echo tests/data/params data/params ;;
        fuzz_opencrg) echo tests/data/opencrg tests/data/opencrg/broken tests/data/opencrg/crg-txt ;;
        fuzz_erd) echo tests/data/erd ;;
        fuzz_profile_text) echo tests/data/profile_text ;;
        fuzz_drive_file | fuzz_route_spec) echo data/routes ;;
        fuzz_map_image) echo tests/data/maps ;;
        fuzz_candump) echo tests/data/candump ;;
    esac
}

# Fuzzes one target for $2 seconds; its summary lines go to $3. New corpus
# entries go to a scratch directory ($4), never into the repository.
fuzz_one() {
    local target=$1 seconds=$2 report=$3 scratch=$4
    local name seed seeds=()
    name=$(basename "$target")
    for seed in $(fuzz_seeds "$name"); do seeds+=("../../$seed"); done
    mkdir -p "$scratch/$name"
    (cd build/fuzz && "../../$target" -max_total_time="$seconds" -print_final_stats=1 \
        -artifact_prefix="$PWD/$name-" "$scratch/$name" "${seeds[@]}" 2>&1 |
        grep -E '^(Done|==|SUMMARY|stat::number_of_executed_units)') >"$report" || true
}

# Runs every fuzz target for $1 seconds each, as many at once as there are
# cores. A crash fails the run and leaves the input in build/fuzz.
run_fuzzers() {
    local seconds=$1
    local scratch
    scratch=$(mktemp -d)
    local targets=(build/fuzz/bin/fuzz_*)
    local jobs
    jobs=$(nproc)
    local i
    for ((i = 0; i < ${#targets[@]}; i += jobs)); do
        local batch=("${targets[@]:i:jobs}") target names=()
        for target in "${batch[@]}"; do names+=("$(basename "$target")"); done
        log "fuzzing ${names[*]} for ${seconds}s"
        for target in "${batch[@]}"; do
            fuzz_one "$target" "$seconds" "$scratch/$(basename "$target").report" "$scratch" &
        done
        wait
        for target in "${batch[@]}"; do
            sed "s/^/  $(basename "$target"): /" "$scratch/$(basename "$target").report"
        done
    done
    local failed=0 name
    for target in "${targets[@]}"; do
        name=$(basename "$target")
        if ls build/fuzz/"$name"-crash-* build/fuzz/"$name"-leak-* build/fuzz/"$name"-timeout-* >/dev/null 2>&1; then
            echo "error: $name found a failing input: $(ls build/fuzz/"$name"-*-*)" >&2
            failed=1
        fi
    done
    rm -rf "$scratch"
    return "$failed"
}
