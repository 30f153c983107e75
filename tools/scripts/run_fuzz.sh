#!/usr/bin/env bash
# Builds the libFuzzer targets (clang-14, ASan + UBSan) in build/asan and runs each
# for SECONDS (default 60) with a fixed seed. Prints per target the executions run
# and any crash; exits 1 when a target crashed (its input is in build/asan/findings/).
#   tools/scripts/run_fuzz.sh [SECONDS]
# Environment: FUZZ_JOBS (build jobs, default 2), FUZZ_TARGETS (default: all six).
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds="${1:-60}"
jobs="${FUZZ_JOBS:-2}"
targets="${FUZZ_TARGETS:-manifest scenario scene robot overlay step_scan}"

# The fuzz targets live in the asan preset's build (clang-14, ASan + UBSan), which
# run_tests.sh asan builds too; bootstrap installs clang and its runtimes.
bash tools/scripts/bootstrap.sh asan
cmake --preset asan >/dev/null
build_targets=()
for target in $targets; do build_targets+=("${target}_fuzz"); done
cmake --build --preset asan -j "$jobs" --target "${build_targets[@]}"
build=build/asan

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
    corpus="$build/tests/fuzz/corpus/$target"
    work="$build/work/$target"
    findings="$build/findings/$target"
    mkdir -p "$work" "$findings"
    log="$build/$target.log"
    status=0
    "$build/tests/fuzz/${target}_fuzz" "$work" "$corpus" -seed=1 \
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
