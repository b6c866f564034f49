// The browser finder and installer behind scripts/chromium.mjs and scripts/firefox.mjs: one
// order for every browser ($<NAME>_PATH, else a system binary on the PATH, else the browser the
// test tool downloads), and one way to install a missing one (that download where its host
// answers, else Debian's or Ubuntu's package as root with apt-get), never prompting.
import { spawnSync } from "node:child_process";
import { existsSync } from "node:fs";
import { delimiter, join } from "node:path";

/**
 * What the finder needs to know of one browser.
 *
 * @typedef {{
 *   name: string,
 *   pathVar: string,
 *   systemNames: string[],
 *   download: { label: string, what: string, host: (env: Record<string, string | undefined>) => string,
 *     command: (env: Record<string, string | undefined>) => string[] },
 *   aptPackages: string[],
 *   hint: string,
 * }} BrowserSpec
 */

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
export function runCommand(command, args, extraEnv = {}) {
  const result = spawnSync(command, args, { stdio: "inherit", env: { ...process.env, ...extraEnv } });
  return result.status === 0;
}

/** The first of `names` in a directory of the PATH, or undefined. */
export const which = (env, exists, ...names) => {
  for (const dir of (env.PATH ?? "").split(delimiter).filter(Boolean)) {
    for (const name of names) {
      const path = join(dir, name);
      if (exists(path)) return path;
    }
  }
  return undefined;
};

/**
 * A browser, or why there is none.
 *
 * @param {BrowserSpec} spec
 * @param {{ env?: Record<string, string | undefined>, exists?: (path: string) => boolean,
 *   own?: () => string | undefined }} [deps] `own`: where the download would be
 * @returns {{ path: string, source: string } | { path: null, problem: string }}
 */
export function findBrowser(spec, { env = process.env, exists = existsSync, own = () => undefined } = {}) {
  const chosen = env[spec.pathVar];
  if (chosen) {
    return exists(chosen)
      ? { path: chosen, source: spec.pathVar }
      : { path: null, problem: `${spec.pathVar}=${chosen} does not exist` };
  }
  const system = which(env, exists, ...spec.systemNames);
  if (system) return { path: system, source: "system" };
  const downloaded = own();
  if (downloaded && exists(downloaded)) return { path: downloaded, source: spec.download.label };
  return { path: null, problem: `no ${spec.name} found` };
}

/**
 * `apt-get install -y` as root on Debian or Ubuntu, running `apt-get update` only before the
 * first install of `session` (one session per `npm test`). False where apt-get cannot be used.
 *
 * @param {string[]} packages
 * @param {{ env: Record<string, string | undefined>, exists: (path: string) => boolean, isRoot: boolean,
 *   run: (command: string, args: string[], env?: Record<string, string>) => boolean,
 *   session: { updated: boolean } }} deps
 */
export function aptInstall(packages, { env, exists, isRoot, run, session }) {
  const aptGet = which(env, exists, "apt-get");
  if (!isRoot || !aptGet || !exists("/etc/debian_version")) return false;
  const quiet = { DEBIAN_FRONTEND: "noninteractive" };
  if (!session.updated) {
    if (!run(aptGet, ["update", "-qq"], quiet)) return false;
    session.updated = true;
  }
  return run(aptGet, ["install", "-y", "-qq", "--no-install-recommends", ...packages], quiet);
}

/**
 * @typedef {{ env?: Record<string, string | undefined>, exists?: (path: string) => boolean,
 *   own?: () => string | undefined, canReach?: (url: string) => Promise<boolean>,
 *   run?: (command: string, args: string[], env?: Record<string, string>) => boolean,
 *   isRoot?: boolean, log?: (line: string) => void, session?: { updated: boolean } }} EnsureDeps
 */

/**
 * Finds the browser, installing it when there is none.
 *
 * @param {BrowserSpec} spec
 * @param {EnsureDeps} [deps] injectable for tests
 * @returns {Promise<{ ok: true, path: string, installed: string | null } | { ok: false, message: string }>}
 */
export async function ensure(
  spec,
  {
    env = process.env,
    exists = existsSync,
    own = () => undefined,
    canReach = reachable,
    run = runCommand,
    isRoot = process.getuid?.() === 0,
    log = (line) => console.log(line),
    session = { updated: false },
  } = {},
) {
  const find = () => findBrowser(spec, { env, exists, own });
  const first = find();
  if (first.path) return { ok: true, path: first.path, installed: null };
  if (env[spec.pathVar]) return { ok: false, message: `${first.problem}: ${spec.hint}` };

  const host = spec.download.host(env);
  if (await canReach(host)) {
    log(`browser: no ${spec.name} found; installing ${spec.download.what} from ${host}`);
    const [command, ...args] = spec.download.command(env);
    if (command && run(command, args)) {
      const found = find();
      if (found.path) return { ok: true, path: found.path, installed: spec.download.label };
    }
  } else {
    log(`browser: no ${spec.name} found, and ${host} cannot be reached`);
  }
  if (isRoot && which(env, exists, "apt-get") && exists("/etc/debian_version")) {
    log(`browser: installing ${spec.aptPackages.join(" ")} with apt-get`);
    if (aptInstall(spec.aptPackages, { env, exists, isRoot, run, session })) {
      const found = find();
      if (found.path) return { ok: true, path: found.path, installed: "apt-get" };
    }
  }
  return { ok: false, message: spec.hint };
}
