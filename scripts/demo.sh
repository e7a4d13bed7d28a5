#!/usr/bin/env bash
# Quick-start command 1: builds and starts the web demo (built-in synthetic samples) on localhost.
#   bash scripts/demo.sh [--port N]     web app at http://127.0.0.1:4173/ (Ctrl-C stops it)
#   bash scripts/demo.sh --cli [...]    the native CLI demo instead (lieshape demo [...])
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "${1:-}" = "--cli" ]; then
  shift
  LIESHAPE_SETUP_MINIMAL=1 scripts/setup.sh
  scripts/build-native.sh >/dev/null
  exec ./build/bin/lieshape demo "$@"
fi
port=4173
if [ "${1:-}" = "--port" ]; then port="$2"; fi
scripts/setup.sh
echo "demo: building the wasm module, the npm package and the web app (first run takes a few minutes)"
scripts/build-web.sh
echo "demo: open http://127.0.0.1:${port}/ (built-in synthetic samples; drop CMU ASF/AMC files to analyse real motions)"
exec npx vite preview --config web/vite.config.mjs --host 127.0.0.1 --port "$port" --strictPort
