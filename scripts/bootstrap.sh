#!/usr/bin/env bash
# Installs the Debian packages bioloc builds against, and only those that are missing.
# clang and its runtime (libFuzzer, sanitizers) are for CI's fuzz job (scripts/fuzz.sh).
# Idempotent: on a machine that has everything it installs nothing and needs no network.
set -euo pipefail

packages=(
  g++ cmake make pkg-config
  libeigen3-dev libtbb-dev libpcl-dev liboctomap-dev robin-map-dev
  libyaml-cpp-dev libcli11-dev nlohmann-json3-dev zlib1g-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  python3 python3-matplotlib
  pybind11-dev python3-dev python3-numpy python3-pytest
  python3-distributed python3-pandas python3-yaml python3-tqdm python3-psutil
  librosbag-dev libsensor-msgs-dev libnav-msgs-dev libtf2-msgs-dev
  clang libclang-rt-dev
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "bootstrap: all ${#packages[@]} packages present"
  exit 0
fi

echo "bootstrap: installing ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update
"${sudo_cmd[@]}" apt-get install -y --no-install-recommends "${missing[@]}"
