#!/usr/bin/env bash
# Installs the Debian packages greenpack needs (once), then configures and builds it in
# ./build (Release). Safe to run again: every step is incremental.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
launcher=()
# ccache, where installed, makes rebuilds in several checkouts cheap; the build never needs it.
if command -v ccache > /dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "${launcher[@]}"
cmake --build build -j "$(nproc)"
