#!/usr/bin/env bash
# Installs the Debian packages deltaseek builds against, only those missing.
# Safe to run again; used by both README commands and by .ci/run.
#   tools/scripts/bootstrap.sh          what the Release build and its tests need
#   tools/scripts/bootstrap.sh asan     and clang-14 with its sanitizer and libFuzzer
#                                       runtimes and OpenMP (the asan preset)
set -euo pipefail

packages=(
  build-essential cmake pkg-config git zlib1g-dev libssl-dev
  libembree-dev libeigen3-dev libassimp-dev
  libgtest-dev libbenchmark-dev
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  python3 python3-jsonschema python3-yaml
  python3-dev python3-pybind11 python3-numpy python3-pytest
  libopenmpi-dev openmpi-bin
  help2man
)
if [[ "${1:-}" == asan ]]; then
  packages+=(clang-14 libclang-rt-14-dev libomp-14-dev)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if ((${#missing[@]} == 0)); then
  exit 0
fi

echo "bootstrap: installing ${missing[*]}" >&2
sudo_cmd=()
if [[ $(id -u) -ne 0 ]]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
