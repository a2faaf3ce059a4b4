#!/usr/bin/env bash
# Installs the Debian 12 packages that unpile needs, skipping those already present.
# Safe to run on every build: it calls apt-get only when something is missing.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libeigen3-dev nlohmann-json3-dev libcli11-dev libqhull-dev
  coinor-libclp-dev libbullet-dev libtbb-dev libembree-dev
  libopencv-ml-dev libsvm-dev libxgboost-dev
  libgtest-dev libbenchmark-dev
  python3-dev pybind11-dev python3-numpy python3-pytest python3-jsonschema
  graphviz chromium libmujoco-dev liburdfdom-dev libassimp-dev python3-matplotlib nodejs
  clang-14 libclang-rt-14-dev
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# Debian's nodejs comes without npm (its own package); NodeSource's nodejs has it built in.
command -v npm >/dev/null || missing+=(npm)

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present" >&2
else
  echo "install-deps: installing ${missing[*]}" >&2
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# The viewer's three.js, its bundler and the browser test's driver (web/package-lock.json);
# after this the build needs no network.
web=$(dirname "$0")/../web
if [ ! -d "$web/node_modules" ] || [ "$web/package-lock.json" -nt "$web/node_modules" ]; then
  echo "install-deps: npm ci in web/" >&2
  (cd "$web" && npm ci --no-audit --no-fund --loglevel=error)
fi
