// The Firefox suite's own vitest config (scripts/test-firefox.mjs runs it): one file, one browser,
// waits generous enough for a busy machine; the unit tests' config (vite.config.ts) never sees it.
import { defineConfig } from "vitest/config";

export default defineConfig({
  test: {
    include: ["tests/firefox/**/*.test.ts"],
    environment: "node",
    fileParallelism: false,
    testTimeout: 240_000,
    hookTimeout: 240_000,
    reporters: ["verbose"],
  },
});
