import { defineConfig } from "@playwright/test";
import { existsSync } from "node:fs";

// Debian's Chromium when present (these machines cannot download Playwright's own browser).
const executablePath = process.env.CHROMIUM_PATH ?? (existsSync("/usr/bin/chromium") ? "/usr/bin/chromium" : undefined);
const PORT = 4173;
/** A second server for the same build under a sub-path, as a course site would host it. */
export const SUBPATH_URL = "http://127.0.0.1:4174/course/raytri-lab/";

export default defineConfig({
  testDir: "tests/e2e",
  timeout: 60_000,
  expect: { timeout: 30_000 },
  fullyParallel: true,
  workers: 2,
  retries: 0,
  reporter: "list",
  use: {
    baseURL: `http://127.0.0.1:${PORT}/`,
    viewport: { width: 1280, height: 800 },
    launchOptions: {
      executablePath,
      args: [
        "--no-sandbox",
        "--disable-gpu",
        "--disable-background-networking",
        "--disable-component-update",
        "--disable-sync",
        "--no-first-run",
        // WebGL through SwiftShader, since headless machines have no GPU.
        "--use-angle=swiftshader",
        "--enable-unsafe-swiftshader",
      ],
    },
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
      command: "node tests/e2e/serve-subpath.mjs 4174 /course/raytri-lab/",
      url: SUBPATH_URL,
      reuseExistingServer: !process.env.CI,
      timeout: 30_000,
    },
  ],
});
