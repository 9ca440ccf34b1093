#!/usr/bin/env bash
# Installs the Debian packages msseg needs, then configures and builds it in Release mode.
# Usage: ./scripts/setup.sh [build-dir [cmake-option ...]]   (default: build)
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${1:-build}
shift || true

packages=(build-essential cmake libcgal-dev libcgal-demo libeigen3-dev libtbb-dev
          libboost-graph-dev libboost-test-dev libboost-program-options-dev libpng-dev libosmesa6-dev
          pybind11-dev python3-dev python3-numpy python3-pytest python3-pip python3-setuptools
          python3-venv python3-wheel nlohmann-json3-dev
          libopenmesh-dev doxygen)
./scripts/install_packages.sh "${packages[@]}"

cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release "$@"
cmake --build "$build_dir" -j"$(nproc)"
