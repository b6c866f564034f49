// How this project finds and launches Chromium, shared by Playwright's config, the scripts and
// `npm test` (scripts/ensure-browser.mjs): $CHROMIUM_PATH, else a system Chromium on the PATH,
// else Playwright's own download. Nothing here installs anything; ensureBrowser() does, once.
import { spawnSync } from "node:child_process";
import { existsSync } from "node:fs";
import { createRequire } from "node:module";
import { delimiter, join } from "node:path";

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

/**
 * The browser the page tests use, or why there is none.
 *
 * @param {{ env?: Record<string, string | undefined>, exists?: (path: string) => boolean,
 *   playwright?: () => string | undefined }} [deps] injectable for tests
 * @returns {{ path: string, source: "CHROMIUM_PATH" | "system" | "playwright" } | { path: null, problem: string }}
 */
export function findChromium({ env = process.env, exists = existsSync, playwright = playwrightChromium } = {}) {
  if (env.CHROMIUM_PATH) {
    return exists(env.CHROMIUM_PATH)
      ? { path: env.CHROMIUM_PATH, source: "CHROMIUM_PATH" }
      : { path: null, problem: `CHROMIUM_PATH=${env.CHROMIUM_PATH} does not exist` };
  }
  for (const dir of (env.PATH ?? "").split(delimiter).filter(Boolean)) {
    for (const name of SYSTEM_NAMES) {
      const path = join(dir, name);
      if (exists(path)) return { path, source: "system" };
    }
  }
  const own = playwright();
  if (own && exists(own)) return { path: own, source: "playwright" };
  return { path: null, problem: "no Chromium found" };
}

/** Where Playwright downloads browsers from (its own default unless the user points elsewhere). */
const downloadHost = (env) => env.PLAYWRIGHT_DOWNLOAD_HOST || "https://cdn.playwright.dev";

/** Whether `url` answers at all within `ms` (any HTTP status counts: the host is reachable). */
export async function reachable(url, ms = 4000) {
  try {
    await fetch(url, { method: "HEAD", signal: AbortSignal.timeout(ms) });
    return true;
  } catch {
    return false;
  }
}

/** Runs a command with its output shown; true when it exited 0. */
function runCommand(command, args, extraEnv = {}) {
  const result = spawnSync(command, args, { stdio: "inherit", env: { ...process.env, ...extraEnv } });
  return result.status === 0;
}

const which = (env, exists, name) =>
  (env.PATH ?? "")
    .split(delimiter)
    .filter(Boolean)
    .map((dir) => join(dir, name))
    .find((path) => exists(path));

export const INSTALL_HINT =
  "no Chromium for the page tests: run `npx playwright install chromium` (needs cdn.playwright.dev), or `sudo apt-get install chromium` (Debian/Ubuntu), or set CHROMIUM_PATH to a Chromium or Chrome binary";

/**
 * Finds a browser, installing one when there is none: Playwright's own where its download host
 * answers, else Debian's or Ubuntu's package when running as root with apt-get. Never prompts.
 *
 * @param {{ env?: Record<string, string | undefined>, exists?: (path: string) => boolean,
 *   playwright?: () => string | undefined, canReach?: (url: string) => Promise<boolean>,
 *   run?: (command: string, args: string[], env?: Record<string, string>) => boolean,
 *   isRoot?: boolean, log?: (line: string) => void }} [deps] injectable for tests
 * @returns {Promise<{ ok: true, path: string, installed: string | null } | { ok: false, message: string }>}
 */
export async function ensureBrowser({
  env = process.env,
  exists = existsSync,
  playwright = playwrightChromium,
  canReach = reachable,
  run = runCommand,
  isRoot = process.getuid?.() === 0,
  log = (line) => console.log(line),
} = {}) {
  const find = () => findChromium({ env, exists, playwright });
  const first = find();
  if (first.path) return { ok: true, path: first.path, installed: null };
  if (env.CHROMIUM_PATH) return { ok: false, message: `${first.problem}: ${INSTALL_HINT}` };

  const host = downloadHost(env);
  if (await canReach(host)) {
    log(`browser: none found; installing Playwright's Chromium from ${host}`);
    if (run("npx", ["playwright", "install", "chromium"])) {
      const found = find();
      if (found.path) return { ok: true, path: found.path, installed: "playwright" };
    }
  } else {
    log(`browser: none found, and ${host} cannot be reached`);
  }
  const aptGet = which(env, exists, "apt-get");
  if (isRoot && aptGet && exists("/etc/debian_version")) {
    log("browser: installing Debian's chromium with apt-get");
    const quiet = { DEBIAN_FRONTEND: "noninteractive" };
    if (
      run(aptGet, ["update", "-qq"], quiet) &&
      run(aptGet, ["install", "-y", "-qq", "--no-install-recommends", "chromium", "fonts-dejavu-core"], quiet)
    ) {
      const found = find();
      if (found.path) return { ok: true, path: found.path, installed: "apt-get" };
    }
  }
  return { ok: false, message: INSTALL_HINT };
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
