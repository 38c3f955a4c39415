#!/usr/bin/env bash
# downstream.sh BUILD_DIR DOWNSTREAM_SOURCE SCRATCH CXX: installs BUILD_DIR into SCRATCH/prefix,
# builds DOWNSTREAM_SOURCE against it (nothing of the source tree on its paths) and runs it.
set -euo pipefail
build=$1 source=$2 scratch=$3 cxx=$4
rm -rf "$scratch"
mkdir -p "$scratch"
cmake --install "$build" --prefix "$scratch/prefix" > "$scratch/install.log"
test -f "$scratch/prefix/include/kernels/interaction/contact_law.hpp"
test -f "$scratch/prefix/lib/cmake/greenpack/greenpackConfig.cmake" -o -f "$scratch/prefix/lib64/cmake/greenpack/greenpackConfig.cmake"
cmake -S "$source" -B "$scratch/build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER="$cxx" \
      -DCMAKE_PREFIX_PATH="$scratch/prefix" > "$scratch/configure.log"
cmake --build "$scratch/build" -j2 > "$scratch/build.log"
# The flag reached the consumer's own compile line, not only the package's libraries.
grep -q -- '-ffp-contract=off' "$scratch/build/compile_commands.json" ||
  { echo "downstream: -ffp-contract=off is not on the consumer's compile line" >&2; exit 1; }
if grep -q -- "$(cd "$source/../../.." && pwd)/kernels" "$scratch/build/compile_commands.json"; then
  echo "downstream: the consumer compiled against the source tree, not the install" >&2
  exit 1
fi
"$scratch/build/greenpack_downstream"
