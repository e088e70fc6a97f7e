#!/usr/bin/env bash
# Installs the Debian 12 packages FGControl needs, if any are missing.
# Uses sudo when not run as root. Safe to run again: it installs nothing when
# everything is there.
set -euo pipefail

packages=(
  g++ make cmake ccache pkg-config
  qtbase5-dev libqt5svg5-dev libqt5charts5-dev libeigen3-dev
  libserial-dev libmuparser-dev zlib1g-dev libgraphviz-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  clang libclang-rt-14-dev
  openmpi-bin libopenmpi-dev
  liborocos-kdl-dev
  xvfb xauth python3
  pybind11-dev python3-dev python3-numpy python3-pytest
  dpkg-dev
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "setup-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
