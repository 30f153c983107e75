#!/usr/bin/env bash
# Builds the libFuzzer targets (clang-14, ASan + UBSan) in build/fuzz and runs each
# for SECONDS (default 60) with a fixed seed. Prints per target the executions run
# and any crash; exits 1 when a target crashed (its input is in build/fuzz/findings/).
#   tools/scripts/run_fuzz.sh [SECONDS]
# Environment: FUZZ_JOBS (build jobs, default 2), FUZZ_TARGETS (default: all six).
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds="${1:-60}"
jobs="${FUZZ_JOBS:-2}"
targets="${FUZZ_TARGETS:-manifest scenario scene robot overlay step_scan}"

# clang-14 with its runtime (libFuzzer, sanitizers) and the LLVM OpenMP runtime.
missing=()
command -v clang++-14 >/dev/null || missing+=(clang-14)
ls /usr/lib/llvm-14/lib/clang/14*/lib/linux/libclang_rt.fuzzer-x86_64.a >/dev/null 2>&1 ||
    missing+=(libclang-rt-14-dev)
[ -e /usr/lib/llvm-14/lib/libomp.so ] || missing+=(libomp-14-dev)
if [ "${#missing[@]}" -gt 0 ]; then
    sudo=""
    [ "$(id -u)" -eq 0 ] || sudo="sudo"
    $sudo apt-get update
    $sudo apt-get install -y --no-install-recommends "${missing[@]}"
fi

CC=clang-14 CXX=clang++-14 cmake -S . -B build/fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DDELTASEEK_FUZZ=ON -DDELTASEEK_SANITIZE=ON \
    -DDELTASEEK_BUILD_TESTS=OFF -DDELTASEEK_BUILD_BENCH=OFF >/dev/null
build_targets=()
for target in $targets; do build_targets+=("${target}_fuzz"); done
cmake --build build/fuzz -j "$jobs" --target "${build_targets[@]}"

# Inputs longer than a shipped file plus some growth are not more interesting.
max_len() {
    case "$1" in
        step_scan) echo 16384 ;;
        manifest | scenario) echo 65536 ;;
        *) echo 8192 ;;
    esac
}

export ASAN_OPTIONS="detect_leaks=1:allocator_may_return_null=0:abort_on_error=1"
export LSAN_OPTIONS="suppressions=$PWD/tools/scripts/lsan.supp"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
crashed=0
printf '%-10s %12s  %s\n' target executions result
for target in $targets; do
    corpus="build/fuzz/tests/fuzz/corpus/$target"
    work="build/fuzz/work/$target"
    findings="build/fuzz/findings/$target"
    mkdir -p "$work" "$findings"
    log="build/fuzz/$target.log"
    status=0
    "build/fuzz/tests/fuzz/${target}_fuzz" "$work" "$corpus" -seed=1 \
        -max_total_time="$seconds" -max_len="$(max_len "$target")" -timeout=20 \
        -rss_limit_mb=4096 -print_final_stats=1 -artifact_prefix="$findings/" \
        >"$log" 2>&1 || status=$?
    runs="$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)"
    if [ "$status" -eq 0 ]; then
        result="no crash"
    else
        crashed=1
        artifact="$(ls -t "$findings" 2>/dev/null | head -1)"
        summary="$(grep -m1 -E 'ERROR: (AddressSanitizer|libFuzzer)|runtime error|SUMMARY' "$log" || true)"
        result="CRASH (exit $status): $findings/$artifact; $summary"
    fi
    printf '%-10s %12s  %s\n' "$target" "${runs:-?}" "$result"
done
exit "$crashed"
