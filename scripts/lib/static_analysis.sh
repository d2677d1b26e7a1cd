#!/usr/bin/env bash
# Static analysis of core/ and platform/ (docs/testing.md, "Static analysis"):
# clang-tidy with the repository's .clang-tidy and cppcheck with
# tools/cppcheck-suppressions.txt. Prints every finding and exits 1 on any.
# First it checks that both still find the defects of tests/static/bad.
# Run by ./scripts/test; alone: scripts/lib/static_analysis.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
source scripts/lib/setup.sh

# The host's translation units, with their commands from the host build's
# compile_commands.json: the core's templates used in three scalars
# (tests/static), the C interface, the replay's platform.
HOST_UNITS=(tests/static/core_double.cpp tests/static/core_float.cpp tests/static/core_fixed.cpp
    platform/c/halftruck_c.cpp platform/host/replay_platform.cpp)
# The ECU's, compiled by clang for the target (the core's Arm code paths too):
# "CPU FILE".
TARGET_UNITS=("m4f platform/cortex-m/startup.cpp" "m4f platform/cortex-m/systick.cpp"
    "m4f platform/cortex-m/cortex_m_platform.cpp" "m4f tests/static/core_float.cpp"
    "m3 tests/static/core_fixed.cpp")

# clang's flags for an Arm target: the cross compiler's own C++ and newlib
# headers (not GCC's builtin ones: clang has its own), as the presets build.
target_flags() {
    local cpu
    case "$1" in
        m4f) cpu=(-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16) ;;
        m3) cpu=(-mcpu=cortex-m3 -mthumb -mfloat-abi=soft) ;;
    esac
    local flags=(--target=arm-none-eabi "${cpu[@]}" -std=c++17 -ffreestanding -fno-exceptions -fno-rtti
        -Wall -Wextra -Wshadow -Wconversion -Wno-sign-conversion
        -Icore/include -Iplatform/include -Iplatform/cortex-m)
    local dir
    while read -r dir; do
        case "$dir" in */arm-none-eabi/include*) flags+=(-isystem "$(realpath "$dir")") ;; esac
    done < <(arm-none-eabi-g++ "${cpu[@]}" -E -v -x c++ /dev/null 2>&1 |
        sed -n '/#include <...> search starts here/,/End of search list/p' | sed 's/^ //')
    echo "${flags[@]}"
}

# One clang-tidy run, its findings on stdout; "host FILE" or "CPU FILE".
# -Wno-unknown-warning-option: the host's commands are GCC's (-Wno-subobject-linkage).
tidy_one() {
    local kind=$1 file=$2
    if [ "$kind" = host ]; then
        clang-tidy --quiet -p build/host --extra-arg=-Wno-unknown-warning-option "$file" 2>&1
    else
        # shellcheck disable=SC2046
        clang-tidy --quiet "$file" -- $(target_flags "$kind") 2>&1
    fi
}
export -f tidy_one target_flags

CPPCHECK=(cppcheck --enable=warning,style,performance,portability --std=c++17 --language=c++ --inline-suppr -q
    --error-exitcode=1 --template='{file}:{line}:{column}: {severity}: {message} [{id}]')

# The defects of tests/static/bad/findings.cpp, each named in an "expect" line,
# must all be found: a check that stopped working (a config that matches
# nothing, a tool that exits 0) fails here.
check_finds_defects() {
    local bad=tests/static/bad/findings.cpp out missing=0 check
    out=$(clang-tidy --quiet "$bad" -- -std=c++17 2>&1 || true)
    out+=$("${CPPCHECK[@]}" "$bad" 2>&1 || true)
    for check in $(sed -n 's|^ *// expect [a-z-]*: ||p' "$bad"); do
        if ! grep -q "[[,]${check}[],]" <<<"$out"; then
            echo "error: static analysis no longer finds $check in $bad" >&2
            missing=1
        fi
    done
    return "$missing"
}

ensure_packages "${HOST_PACKAGES[@]}" "${ANALYSIS_PACKAGES[@]}" "${TARGET_PACKAGES[@]}"
start=$SECONDS
check_finds_defects
cmake --preset host >/dev/null  # compile_commands.json, without building

status=0
report=$(mktemp)
trap 'rm -f "$report"' EXIT
# Two at a time (the machine's cores); each unit's findings printed whole.
{
    for unit in "${HOST_UNITS[@]}"; do echo "host $unit"; done
    printf '%s\n' "${TARGET_UNITS[@]}"
} | xargs -P 2 -L 1 bash -c 'out=$(tidy_one "$0" "$1") || { printf "%s\n" "$out"; exit 1; }' >"$report" 2>&1 ||
    status=1
if [ "$status" -ne 0 ]; then
    cat "$report"
    echo "error: clang-tidy found the above in core/ or platform/ (.clang-tidy)" >&2
fi
tidy_s=$((SECONDS - start))

# cppcheck: the host's configuration, then the ECU's (the Arm branches).
cppcheck_status=0
"${CPPCHECK[@]}" -j 2 --suppressions-list=tools/cppcheck-suppressions.txt -Icore/include -Iplatform/include \
    -Iplatform/c/include -Ibuild/host/platform/c/include -Iplatform/host -Iplatform/cortex-m -DHALFTRUCK_C_SCALAR_DOUBLE \
    "${HOST_UNITS[@]}" platform/cortex-m/*.cpp || cppcheck_status=1
"${CPPCHECK[@]}" -j 2 --suppressions-list=tools/cppcheck-suppressions.txt -Icore/include -Iplatform/include \
    -Iplatform/cortex-m -D__arm__ -D__ARM_FP=4 tests/static/core_float.cpp tests/static/core_fixed.cpp \
    platform/cortex-m/*.cpp || cppcheck_status=1
# The C interface in the ECUs' scalars too (the M4F's float, the M3's fixed point):
# the host's build is of the double one (its -DHALFTRUCK_C_SCALAR_DOUBLE above).
for scalar in FLOAT FIXED; do
    "${CPPCHECK[@]}" --suppressions-list=tools/cppcheck-suppressions.txt -Icore/include -Iplatform/include \
        -Iplatform/c/include -Ibuild/host/platform/c/include -Iplatform/host "-DHALFTRUCK_C_SCALAR_$scalar" \
        platform/c/halftruck_c.cpp || cppcheck_status=1
done
if [ "$cppcheck_status" -ne 0 ]; then
    echo "error: cppcheck found the above in core/ or platform/ (tools/cppcheck-suppressions.txt)" >&2
    status=1
fi
log "static analysis took $((SECONDS - start)) s (clang-tidy ${tidy_s} s, $((${#HOST_UNITS[@]} + ${#TARGET_UNITS[@]})) units)"
exit "$status"
