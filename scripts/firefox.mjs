// How the Firefox suite (tests/firefox/) finds Firefox and a display for it: $FIREFOX_PATH, else
// a system firefox-esr or firefox on the PATH, else one @puppeteer/browsers downloaded into
// Puppeteer's cache (the order and the installer are scripts/find-browser.mjs's, shared with
// Chromium). Headless Firefox has no WebGL here, so without an X display the suite runs under
// xvfb-run; where there is neither, Firefox runs headless and the page shows its flat SVG view.
import { existsSync } from "node:fs";
import { homedir } from "node:os";
import { join } from "node:path";
import { Cache } from "@puppeteer/browsers";
import { aptInstall, ensure, findBrowser, reachable, runCommand, which } from "./find-browser.mjs";

/** Where @puppeteer/browsers keeps its downloads: Puppeteer's own default cache. */
export const cacheDir = (env = process.env) =>
  env.PUPPETEER_CACHE_DIR || join(env.HOME || homedir(), ".cache", "puppeteer");

/** The newest Firefox @puppeteer/browsers installed into the cache, if any. */
export function puppeteerFirefox(env = process.env) {
  try {
    const installed = new Cache(cacheDir(env)).getInstalledBrowsers().filter((b) => b.browser === "firefox");
    return installed.at(-1)?.executablePath;
  } catch {
    return undefined;
  }
}

export const INSTALL_HINT =
  "no Firefox for the Firefox suite: run `sudo apt-get install firefox-esr xvfb` (Debian/Ubuntu), or `npx @puppeteer/browsers install firefox@esr --path ~/.cache/puppeteer` (needs archive.mozilla.org), or set FIREFOX_PATH to a Firefox binary";

/** @type {import("./find-browser.mjs").BrowserSpec} */
export const FIREFOX = {
  name: "Firefox",
  pathVar: "FIREFOX_PATH",
  systemNames: ["firefox-esr", "firefox"],
  download: {
    label: "puppeteer",
    what: "Firefox ESR with @puppeteer/browsers",
    // Mozilla's archive unless the user points at a mirror of it ($FIREFOX_DOWNLOAD_HOST).
    host: (env) => env.FIREFOX_DOWNLOAD_HOST || "https://archive.mozilla.org",
    command: (env) => [
      "npx",
      "@puppeteer/browsers",
      "install",
      "firefox@esr",
      "--path",
      cacheDir(env),
      ...(env.FIREFOX_DOWNLOAD_HOST ? ["--base-url", `${env.FIREFOX_DOWNLOAD_HOST}/pub/firefox/releases`] : []),
    ],
  },
  // xvfb-run needs xauth; Debian's xvfb only recommends it.
  aptPackages: ["firefox-esr", "xvfb", "xauth"],
  hint: INSTALL_HINT,
};

/**
 * Firefox, or why there is none.
 *
 * @param {{ env?: Record<string, string | undefined>, exists?: (path: string) => boolean,
 *   own?: () => string | undefined }} [deps] injectable for tests
 */
export function findFirefox({ env = process.env, own = () => puppeteerFirefox(env), ...deps } = {}) {
  return findBrowser(FIREFOX, { env, own, ...deps });
}

/**
 * Finds Firefox, installing it when there is none, and says how it will get a display:
 * `DISPLAY` (there is one), `xvfb-run` (installed as root on Debian when missing) or `headless`.
 *
 * @param {import("./find-browser.mjs").EnsureDeps} [deps] injectable for tests
 * @returns {Promise<{ ok: true, path: string, installed: string | null,
 *   display: "DISPLAY" | "xvfb-run" | "headless" } | { ok: false, message: string }>}
 */
export async function ensureFirefox({
  env = process.env,
  exists = existsSync,
  own = () => puppeteerFirefox(env),
  canReach = reachable,
  run = runCommand,
  isRoot = process.getuid?.() === 0,
  log = (line) => console.log(line),
  session = { updated: false },
} = {}) {
  const deps = { env, exists, own, canReach, run, isRoot, log, session };
  const found = await ensure(FIREFOX, deps);
  if (!found.ok) return found;
  if (env.DISPLAY) return { ...found, display: "DISPLAY" };
  if (which(env, exists, "xvfb-run")) return { ...found, display: "xvfb-run" };
  if (isRoot && exists("/etc/debian_version")) {
    log("browser: no X display and no xvfb-run; installing xvfb with apt-get");
    if (aptInstall(["xvfb", "xauth"], deps) && which(env, exists, "xvfb-run")) {
      return { ...found, installed: [found.installed, "xvfb"].filter(Boolean).join(" + "), display: "xvfb-run" };
    }
  }
  log("browser: no X display and no xvfb-run: Firefox runs headless, without WebGL (the page's flat view)");
  return { ...found, display: "headless" };
}
