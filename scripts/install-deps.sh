#!/usr/bin/env bash
# Installs the Debian packages Fluidize builds against, only when one is missing.
source "$(dirname "$0")/common.sh"

packages=(
  cmake ninja-build g++ clang pkg-config
  libeigen3-dev libhdf5-dev libyaml-cpp-dev libcli11-dev
  libgtest-dev libgmock-dev
  python3-numpy python3-h5py python3-matplotlib
)

install_missing_packages install-deps "${packages[@]}"
