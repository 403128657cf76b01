#!/usr/bin/env bash
# Installs every Debian 12 package that motiongen's build, tests and tools need.
# Idempotent and non-interactive; run as root (or with sudo available).
set -euo pipefail
packages=(
  # build
  cmake ninja-build g++ pkg-config
  # libraries
  nlohmann-json3-dev libcli11-dev libgtest-dev libgmock-dev libbenchmark-dev zlib1g-dev
  libcpp-httplib-dev libssl-dev libtbb-dev libsvm-dev libeigen3-dev libtorch-dev libopenblas0-openmp
  libtinygltf-dev libgd-dev libassimp-dev libgloo-dev
  # the Python package (built for /usr/bin/python3; numpy is its interface), its tests and example
  pybind11-dev python3-dev python3-numpy python3-pytest python3-matplotlib
  # fuzzing (libFuzzer), sanitizers (TSan with libomp)
  clang libclang-rt-14-dev libomp-14-dev
  # formatting rule (scripts/format.sh)
  clang-format-14
  # interop test client, plots, browser test, reference values
  blender gnuplot-nox chromium python3-torch
  # viewer assets (three.js from npm)
  nodejs
)
command -v npm >/dev/null 2>&1 || packages+=(npm)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
else
  echo "setup: installing ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -q
  $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

# The viewer's three.js, from the npm registry (web/package-lock.json pins it).
web=$(cd "$(dirname "$0")/../web" && pwd)
if [ ! -f "$web/node_modules/three/build/three.module.js" ]; then
  echo "setup: npm ci in web/"
  (cd "$web" && npm ci --no-audit --no-fund --loglevel=error)
fi
