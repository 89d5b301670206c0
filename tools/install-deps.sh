#!/usr/bin/env bash
# Install the Debian packages PLANTCELL needs, only those that are missing.
# Idempotent: a second call installs nothing and does not touch the network.
set -euo pipefail

PKGS=(
  build-essential cmake pkg-config ca-certificates xz-utils dpkg-dev
  openmpi-bin libopenmpi-dev
  python3 python3-dev python3-numpy python3-pytest python3-matplotlib python3-yaml
  python3-scipy python3-skimage
  libeigen3-dev googletest libgtest-dev libyaml-dev
  libpng-dev zlib1g-dev
  liblapack-dev  # LAMMPS' RHEO package (tools/check-lammps-api.sh, bench/rheo_reference.py)
)

missing=()
for p in "${PKGS[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "plantcell: all Debian packages present"
  exit 0
fi

if [ "$(id -u)" -ne 0 ]; then
  echo "plantcell: missing Debian packages: ${missing[*]}" >&2
  echo "plantcell: run as root (or install them with sudo apt-get install ...)" >&2
  exit 1
fi

echo "plantcell: installing Debian packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
