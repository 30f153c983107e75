#!/usr/bin/env bash
# Installs what is missing, builds deltaseek and runs every test suite.
#   tools/scripts/run_tests.sh          Release build (README's test command)
#   tools/scripts/run_tests.sh asan     AddressSanitizer + UBSan build of the tests (clang-14,
#                                       with the libFuzzer targets)
set -euo pipefail
cd "$(dirname "$0")/../.."
preset="${1:-release}"
bash tools/scripts/bootstrap.sh "$preset"
jobs="$(nproc 2>/dev/null || echo 2)"
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset" -j "$jobs"
ctest --preset "$preset" -j "$jobs"
