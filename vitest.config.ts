import { defineConfig } from 'vitest/config';

// The suite tests the built package (dist/): run `npm run build` first (scripts/test.sh does).
export default defineConfig({
  test: {
    include: ['tests/js/**/*.test.ts'],
    testTimeout: 120_000,
    hookTimeout: 120_000,
    maxWorkers: 2,
  },
});
