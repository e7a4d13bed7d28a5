#!/usr/bin/env bash
# Quick-start command 1: runs the lieshape demo on built-in synthetic data.
set -euo pipefail
cd "$(dirname "$0")/.."
LIESHAPE_SETUP_MINIMAL=1 scripts/setup.sh
scripts/build-native.sh >/dev/null
./build/bin/lieshape demo "$@"
