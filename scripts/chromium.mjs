// How this project finds and launches Chromium, shared by Playwright's config, the scripts and
// `npm test` (scripts/ensure-browser.mjs): $CHROMIUM_PATH, else a system Chromium on the PATH,
// else Playwright's own download (the order and the installer are scripts/find-browser.mjs's).
// Nothing here installs anything; ensureBrowser() does, once.
import { createRequire } from "node:module";
import { ensure, findBrowser } from "./find-browser.mjs";

export { reachable } from "./find-browser.mjs";

/** Names a system Chromium (or Chrome) has on the PATH: Debian, Ubuntu, Fedora, Google's. */
export const SYSTEM_NAMES = ["chromium", "chromium-browser", "google-chrome-stable", "google-chrome"];

/** Where Playwright's own Chromium would be (whether or not it was downloaded). */
export function playwrightChromium() {
  try {
    const { chromium } = createRequire(import.meta.url)("playwright-core");
    return /** @type {string} */ (chromium.executablePath());
  } catch {
    return undefined;
  }
}

export const INSTALL_HINT =
  "no Chromium for the page tests: run `npx playwright install chromium` (needs cdn.playwright.dev), or `sudo apt-get install chromium` (Debian/Ubuntu), or set CHROMIUM_PATH to a Chromium or Chrome binary";

/** @type {import("./find-browser.mjs").BrowserSpec} */
export const CHROMIUM = {
  name: "Chromium",
  pathVar: "CHROMIUM_PATH",
  systemNames: SYSTEM_NAMES,
  download: {
    label: "playwright",
    what: "Playwright's Chromium",
    // Playwright's own default unless the user points elsewhere.
    host: (env) => env.PLAYWRIGHT_DOWNLOAD_HOST || "https://cdn.playwright.dev",
    command: () => ["npx", "playwright", "install", "chromium"],
  },
  aptPackages: ["chromium", "fonts-dejavu-core"],
  hint: INSTALL_HINT,
};

/**
 * The browser the page tests use, or why there is none.
 *
 * @param {{ env?: Record<string, string | undefined>, exists?: (path: string) => boolean,
 *   playwright?: () => string | undefined }} [deps] injectable for tests
 */
export function findChromium({ playwright = playwrightChromium, ...deps } = {}) {
  return findBrowser(CHROMIUM, { ...deps, own: playwright });
}

/**
 * Finds Chromium, installing it when there is none: Playwright's own where its download host
 * answers, else Debian's or Ubuntu's package when running as root with apt-get.
 *
 * @param {Omit<import("./find-browser.mjs").EnsureDeps, "own"> & { playwright?: () => string | undefined }} [deps]
 */
export function ensureBrowser({ playwright = playwrightChromium, ...deps } = {}) {
  return ensure(CHROMIUM, { ...deps, own: playwright });
}

/** The browser Playwright launches (undefined: Playwright's own default, which then says what is missing). */
export const executablePath = process.env.CHROMIUM_PATH ?? findChromium().path ?? undefined;

/** Headless flags for machines with no GPU and no outside network. */
export const args = [
  "--no-sandbox",
  "--disable-gpu",
  "--disable-background-networking",
  "--disable-component-update",
  "--disable-sync",
  "--no-first-run",
  // WebGL through SwiftShader, since there is no GPU.
  "--use-angle=swiftshader",
  "--enable-unsafe-swiftshader",
];
