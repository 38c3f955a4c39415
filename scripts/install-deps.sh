#!/usr/bin/env bash
# Install greenpack's build and run dependencies from Debian 12 packages.
# Idempotent: packages already present are left as they are. Needs root (or sudo).
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libtbb-dev libeigen3-dev libhdf5-dev
  libosmesa6-dev libegl-dev libegl-mesa0 libpng-dev libcairo2-dev fonts-dejavu-core
  libgtest-dev libbenchmark-dev
  libtomlplusplus-dev libcli11-dev nlohmann-json3-dev
  libplplot-dev plplot-driver-cairo
  libopenmpi-dev openmpi-bin
  jq hdf5-tools  # the MPI cases compare one-process and multi-rank outputs with jq and h5dump
)
# The peer used by the benchmarks only; tests never need it.
if [[ "${GREENPACK_WITH_LAMMPS:-0}" == 1 ]]; then packages+=(lammps); fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

sudo_cmd=()
if [[ $(id -u) -ne 0 ]]; then sudo_cmd=(sudo); fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
