#!/usr/bin/env bash
# Installs what is missing, builds deltaseek (Release) and runs the main job: the
# Hall B study on the shipped scene, with its report in out/hall_b/ (study.md,
# index.html, study.json, study.csv, figures). Extra arguments go to `deltaseek study`.
set -euo pipefail
cd "$(dirname "$0")/../.."
bash tools/scripts/bootstrap.sh
jobs="$(nproc 2>/dev/null || echo 2)"
cmake --preset release >/dev/null
cmake --build --preset release -j "$jobs" --target deltaseek_cli
mkdir -p out
build/release/deltaseek study --out out/hall_b "$@"
