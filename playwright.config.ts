import { defineConfig } from "@playwright/test";
// Debian's Chromium when present (these machines cannot download Playwright's own browser).
import { args, executablePath } from "./scripts/chromium.mjs";
// E2E_PORT lets two checkouts test side by side without reusing each other's server.
const PORT = Number(process.env.E2E_PORT ?? 4173);
const SUBPATH_PORT = PORT + 1;
/** A second server for the same build under a sub-path, as a course site would host it. */
export const SUBPATH_URL = `http://127.0.0.1:${SUBPATH_PORT}/course/raytri-lab/`;

export default defineConfig({
  testDir: "tests/e2e",
  // Generous: on a loaded 2-core machine a page test with a Python restart takes 30–40 s.
  timeout: 120_000,
  expect: { timeout: 30_000 },
  fullyParallel: true,
  workers: 2,
  retries: 0,
  reporter: "list",
  use: {
    baseURL: `http://127.0.0.1:${PORT}/`,
    viewport: { width: 1280, height: 800 },
    // The service worker precaches ~17 MB: only offline.spec.ts lets it run.
    serviceWorkers: "block",
    launchOptions: { executablePath, args },
  },
  // The built site, as a user gets it (npm test builds first).
  webServer: [
    {
      command: `npx vite preview --port ${PORT} --strictPort --host 127.0.0.1`,
      url: `http://127.0.0.1:${PORT}/`,
      reuseExistingServer: !process.env.CI,
      timeout: 30_000,
    },
    {
      command: `node tests/e2e/serve-subpath.mjs ${SUBPATH_PORT} /course/raytri-lab/`,
      url: SUBPATH_URL,
      reuseExistingServer: !process.env.CI,
      timeout: 30_000,
    },
  ],
});
