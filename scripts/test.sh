#!/usr/bin/env bash
# The whole test suite: OpenMP (1 and 2 threads) and Serial, then the Serial debug build
# under AddressSanitizer and UndefinedBehaviorSanitizer, then the unit tests of a Serial build with Clang (the
# host SIMD lanes against the one-item laws with a second compiler).
source "$(dirname "$0")/common.sh"
bash scripts/install-deps.sh
build_preset openmp
ctest --preset openmp
build_preset serial-debug
ctest --preset serial-debug
build_preset clang
ctest --preset clang
