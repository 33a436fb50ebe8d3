#!/usr/bin/env bash
# Installs the Debian packages kerf needs (only the missing ones), then configures and
# builds kerf in build/ (Release). Safe to run again: it only does what is missing.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"

packages=(
  build-essential cmake pkg-config git
  libopenmpi-dev openmpi-bin petsc-dev libblas3 liblapack3 libhdf5-openmpi-dev libmetis-dev
  libeigen3-dev libvtk9-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  libgtest-dev libbenchmark-dev
  python3 python3-numpy python3-scipy python3-matplotlib python3-h5py python3-yaml
)
source "$root/scripts/packages.sh"
install_missing "${packages[@]}"

jobs=$(nproc)
if [ ! -f build/CMakeCache.txt ]; then
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
fi
cmake --build build -j "$jobs"
