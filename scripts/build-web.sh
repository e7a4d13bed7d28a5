#!/usr/bin/env bash
# Builds the web demo into web/dist/: the npm package (wasm module + TypeScript -> dist/) unless
# LIESHAPE_SKIP_PKG_BUILD=1 (when the caller has just built it), then the Vite app.
set -euo pipefail
cd "$(dirname "$0")/.."
export NODE_PATH=/usr/share/nodejs  # emcc's JS optimizer needs acorn (../shared/TOOLCHAIN.md)
if [ "${LIESHAPE_SKIP_PKG_BUILD:-0}" != 1 ]; then
  npm run --silent build >/dev/null
fi
npx vite build --config web/vite.config.mjs --logLevel warn
