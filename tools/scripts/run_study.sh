#!/usr/bin/env bash
# Installs what is missing, builds deltaseek (Release) and runs the main job on the
# shipped Hall B scene. Extra arguments go to the final command.
set -euo pipefail
cd "$(dirname "$0")/../.."
bash tools/scripts/bootstrap.sh
jobs="$(nproc 2>/dev/null || echo 2)"
cmake --preset release >/dev/null
cmake --build --preset release -j "$jobs" --target deltaseek_cli
build/release/deltaseek poses "$@"
build/release/deltaseek envelope "$@"
