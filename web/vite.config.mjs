// Vite config of the lieshape web demo (web/). The app imports the npm package as `lieshape`,
// resolved to the built package (dist/ at the repository root; override with LIESHAPE_PKG_DIR,
// e.g. a development build), so the worker pool and the .wasm are bundled from there.
import { resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vite';

const web = fileURLToPath(new URL('.', import.meta.url));
const repo = resolve(web, '..');
const pkg = resolve(process.env.LIESHAPE_PKG_DIR ?? resolve(repo, 'dist'));

export default defineConfig({
  root: web,
  base: './',
  publicDir: resolve(web, 'public'),
  resolve: {
    alias: [
      { find: /^lieshape$/, replacement: resolve(pkg, 'index.js') },
      { find: /^lieshape\/(.*)$/, replacement: `${pkg}/$1` },
    ],
  },
  worker: { format: 'es' },
  build: {
    outDir: resolve(web, 'dist'),
    emptyOutDir: true,
    target: 'es2022',
    chunkSizeWarningLimit: 1200,
    rollupOptions: {
      input: {
        main: resolve(web, 'index.html'),
        teaching: resolve(web, 'teaching.html'),
      },
    },
  },
  server: { fs: { allow: [repo, pkg] } },
  preview: { host: '127.0.0.1' },
});
