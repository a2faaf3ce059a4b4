#!/usr/bin/env bash
# Installs the Debian 12 packages that unpile needs, skipping those already present.
# Safe to run on every build: it calls apt-get only when something is missing.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libeigen3-dev nlohmann-json3-dev libcli11-dev libqhull-dev
  coinor-libclp-dev libbullet-dev libtbb-dev libembree-dev
  libgtest-dev libbenchmark-dev
  python3-dev pybind11-dev python3-numpy python3-pytest python3-jsonschema
  clang-14 libclang-rt-14-dev
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present" >&2
  exit 0
fi

echo "install-deps: installing ${missing[*]}" >&2
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
