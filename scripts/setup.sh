#!/usr/bin/env bash
# Installs what lieshape needs on a Debian 12 machine; idempotent and quick when all is present.
#   scripts/setup.sh            native toolchain + Emscripten + Chromium + npm packages
# Set LIESHAPE_SETUP_MINIMAL=1 to skip Emscripten/Chromium/npm (native C++ only).
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(build-essential cmake g++ libeigen3-dev libgtest-dev libgmock-dev googletest libbenchmark-dev
          nlohmann-json3-dev libcli11-dev libfast-float-dev clang libclang-rt-14-dev libopenmpi-dev openmpi-bin)
if [ "${LIESHAPE_SETUP_MINIMAL:-0}" != 1 ]; then
  packages+=(emscripten chromium nodejs npm)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# Node/npm may come from outside Debian (e.g. a preinstalled Node 20); accept a working binary.
if command -v node >/dev/null && command -v npm >/dev/null; then
  filtered=()
  for p in "${missing[@]}"; do [[ "$p" == nodejs || "$p" == npm ]] || filtered+=("$p"); done
  missing=("${filtered[@]+"${filtered[@]}"}")
fi
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  SUDO=""; [ "$(id -u)" = 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

if [ "${LIESHAPE_SETUP_MINIMAL:-0}" != 1 ] && [ -f package-lock.json ]; then
  stamp=node_modules/.lieshape-lock-stamp
  if [ ! -f "$stamp" ] || ! cmp -s package-lock.json "$stamp"; then
    echo "setup: npm ci"
    npm ci --no-audit --no-fund --loglevel=error
    cp package-lock.json "$stamp"
  fi
fi
