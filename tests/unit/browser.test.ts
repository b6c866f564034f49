// `npm test` finds or installs the page tests' browsers (scripts/chromium.mjs, scripts/firefox.mjs,
// both on scripts/find-browser.mjs): the finder's order, each install path with a stubbed
// installer, Firefox's display, and the one-line stop when nothing can be installed.
import { spawnSync } from "node:child_process";
import { chmodSync, existsSync, mkdirSync, mkdtempSync, readFileSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { describe, expect, it } from "vitest";
import { ensureBrowser, findChromium, INSTALL_HINT } from "../../scripts/chromium.mjs";
import { ensureFirefox, findFirefox, INSTALL_HINT as FIREFOX_HINT } from "../../scripts/firefox.mjs";

const files = (...paths: string[]) => {
  const set = new Set(paths);
  return { set, exists: (path: string) => set.has(path) };
};

describe("findChromium", () => {
  it("prefers $CHROMIUM_PATH, then a system Chromium on the PATH, then Playwright's own", () => {
    const { exists } = files("/opt/c/chrome", "/usr/bin/chromium", "/pw/chrome");
    const playwright = () => "/pw/chrome";
    expect(findChromium({ env: { CHROMIUM_PATH: "/opt/c/chrome", PATH: "/usr/bin" }, exists, playwright })).toEqual({
      path: "/opt/c/chrome",
      source: "CHROMIUM_PATH",
    });
    expect(findChromium({ env: { PATH: "/bin:/usr/bin" }, exists, playwright }).path).toBe("/usr/bin/chromium");
    expect(findChromium({ env: { PATH: "/bin" }, exists, playwright })).toEqual({
      path: "/pw/chrome",
      source: "playwright",
    });
    expect(findChromium({ env: { PATH: "/bin" }, exists: () => false, playwright }).path).toBeNull();
  });

  it("a $CHROMIUM_PATH that does not exist is reported, not silently replaced", () => {
    const found = findChromium({
      env: { CHROMIUM_PATH: "/nope", PATH: "/usr/bin" },
      exists: (p) => p === "/usr/bin/chromium",
    });
    expect(found).toEqual({ path: null, problem: "CHROMIUM_PATH=/nope does not exist" });
  });
});

describe("ensureBrowser", () => {
  const quiet = () => {};

  it("installs nothing when a browser is there", async () => {
    const ran: string[] = [];
    const outcome = await ensureBrowser({
      env: { PATH: "/usr/bin" },
      ...files("/usr/bin/chromium"),
      canReach: async () => true,
      run: (c) => (ran.push(c), true),
      log: quiet,
    });
    expect(outcome).toEqual({ ok: true, path: "/usr/bin/chromium", installed: null });
    expect(ran).toEqual([]);
  });

  it("runs `playwright install chromium` where the download host answers", async () => {
    const { set, exists } = files();
    const ran: string[][] = [];
    const outcome = await ensureBrowser({
      env: { PATH: "/usr/bin" },
      exists,
      playwright: () => "/pw/chrome",
      canReach: async () => true,
      run: (command, args) => {
        ran.push([command, ...args]);
        set.add("/pw/chrome");
        return true;
      },
      log: quiet,
    });
    expect(ran).toEqual([["npx", "playwright", "install", "chromium"]]);
    expect(outcome).toEqual({ ok: true, path: "/pw/chrome", installed: "playwright" });
  });

  it("falls back to apt-get as root on Debian when the host cannot be reached", async () => {
    const { set, exists } = files("/usr/bin/apt-get", "/etc/debian_version");
    const ran: string[][] = [];
    const outcome = await ensureBrowser({
      env: { PATH: "/usr/bin" },
      exists,
      playwright: () => undefined,
      canReach: async () => false,
      run: (command, args) => {
        ran.push([command, ...args]);
        if (args.includes("install")) set.add("/usr/bin/chromium");
        return true;
      },
      isRoot: true,
      log: quiet,
    });
    expect(ran.map((c) => c.slice(0, 2))).toEqual([
      ["/usr/bin/apt-get", "update"],
      ["/usr/bin/apt-get", "install"],
    ]);
    expect(ran[1]).toContain("chromium");
    expect(outcome).toEqual({ ok: true, path: "/usr/bin/chromium", installed: "apt-get" });
  });

  it("stops with one line saying what to install when it cannot install anything", async () => {
    const ran: string[] = [];
    const notRoot = await ensureBrowser({
      env: { PATH: "/usr/bin" },
      ...files("/usr/bin/apt-get", "/etc/debian_version"),
      playwright: () => undefined,
      canReach: async () => false,
      run: (c) => (ran.push(c), true),
      isRoot: false,
      log: quiet,
    });
    expect(notRoot).toEqual({ ok: false, message: INSTALL_HINT });
    expect(ran).toEqual([]);
    expect(INSTALL_HINT).not.toContain("\n");
  });
});

describe("findFirefox", () => {
  it("prefers $FIREFOX_PATH, then firefox-esr or firefox on the PATH, then the one @puppeteer/browsers downloaded", () => {
    const { exists } = files("/opt/ff/firefox", "/usr/bin/firefox-esr", "/bin/firefox", "/cache/firefox");
    const own = () => "/cache/firefox";
    expect(findFirefox({ env: { FIREFOX_PATH: "/opt/ff/firefox", PATH: "/usr/bin" }, exists, own })).toEqual({
      path: "/opt/ff/firefox",
      source: "FIREFOX_PATH",
    });
    expect(findFirefox({ env: { PATH: "/usr/bin:/bin" }, exists, own }).path).toBe("/usr/bin/firefox-esr");
    expect(findFirefox({ env: { PATH: "/bin" }, exists, own }).path).toBe("/bin/firefox");
    expect(findFirefox({ env: { PATH: "/sbin" }, exists, own })).toEqual({
      path: "/cache/firefox",
      source: "puppeteer",
    });
    expect(findFirefox({ env: { FIREFOX_PATH: "/nope", PATH: "/usr/bin" }, exists, own })).toEqual({
      path: null,
      problem: "FIREFOX_PATH=/nope does not exist",
    });
  });
});

describe("ensureFirefox", () => {
  const quiet = () => {};

  it("installs nothing when Firefox and a display are there, and says which display", async () => {
    const ran: string[] = [];
    const base = { ...files("/usr/bin/firefox-esr", "/usr/bin/xvfb-run"), run: (c: string) => (ran.push(c), true) };
    const deps = { ...base, canReach: async () => true, own: () => undefined, log: quiet };
    expect(await ensureFirefox({ ...deps, env: { PATH: "/usr/bin", DISPLAY: ":0" } })).toEqual({
      ok: true,
      path: "/usr/bin/firefox-esr",
      installed: null,
      display: "DISPLAY",
    });
    expect(await ensureFirefox({ ...deps, env: { PATH: "/usr/bin" } })).toMatchObject({ display: "xvfb-run" });
    expect(ran).toEqual([]);
  });

  it("downloads Firefox ESR with @puppeteer/browsers where Mozilla's archive answers", async () => {
    const { set, exists } = files("/usr/bin/xvfb-run");
    const ran: string[][] = [];
    const outcome = await ensureFirefox({
      env: { PATH: "/usr/bin", HOME: "/home/t" },
      exists,
      own: () => (set.has("/cache/firefox") ? "/cache/firefox" : undefined),
      canReach: async (url) => url === "https://archive.mozilla.org",
      run: (command, args) => {
        ran.push([command, ...args]);
        set.add("/cache/firefox");
        return true;
      },
      log: quiet,
    });
    expect(ran).toEqual([
      ["npx", "@puppeteer/browsers", "install", "firefox@esr", "--path", "/home/t/.cache/puppeteer"],
    ]);
    expect(outcome).toEqual({ ok: true, path: "/cache/firefox", installed: "puppeteer", display: "xvfb-run" });
  });

  it("falls back to apt-get as root on Debian: firefox-esr with xvfb, after one apt-get update per session", async () => {
    const { set, exists } = files("/usr/bin/apt-get", "/etc/debian_version");
    const ran: string[][] = [];
    const run = (command: string, args: string[]) => {
      ran.push([command, ...args]);
      for (const name of ["chromium", "firefox-esr"]) if (args.includes(name)) set.add(`/usr/bin/${name}`);
      if (args.includes("xvfb")) set.add("/usr/bin/xvfb-run");
      return true;
    };
    const session = { updated: false };
    const deps = { env: { PATH: "/usr/bin" }, exists, canReach: async () => false, run, isRoot: true, log: quiet };
    await ensureBrowser({ ...deps, playwright: () => undefined, session });
    const outcome = await ensureFirefox({ ...deps, own: () => undefined, session });
    expect(outcome).toEqual({ ok: true, path: "/usr/bin/firefox-esr", installed: "apt-get", display: "xvfb-run" });
    expect(ran.filter((c) => c[1] === "update")).toHaveLength(1);
    expect(ran.at(-1)).toEqual(expect.arrayContaining(["install", "-y", "firefox-esr", "xvfb", "xauth"]));
  });

  it("installs xvfb for a Firefox that has no display; headless (no WebGL) where it cannot", async () => {
    const ran: string[][] = [];
    const { set, exists } = files("/usr/bin/firefox", "/usr/bin/apt-get", "/etc/debian_version");
    const run = (command: string, args: string[]) => {
      ran.push([command, ...args]);
      if (args.includes("xvfb")) set.add("/usr/bin/xvfb-run");
      return true;
    };
    const deps = { env: { PATH: "/usr/bin" }, exists, own: () => undefined, run, log: quiet };
    expect(await ensureFirefox({ ...deps, isRoot: false })).toMatchObject({ ok: true, display: "headless" });
    expect(ran).toEqual([]);
    expect(await ensureFirefox({ ...deps, isRoot: true })).toEqual({
      ok: true,
      path: "/usr/bin/firefox",
      installed: "xvfb",
      display: "xvfb-run",
    });
    expect(ran.map((c) => c[1])).toEqual(["update", "install"]);
  });

  it("stops with one line saying what to install when it cannot install anything", async () => {
    const outcome = await ensureFirefox({
      env: { PATH: "/usr/bin" },
      ...files("/usr/bin/apt-get", "/etc/debian_version"),
      own: () => undefined,
      canReach: async () => false,
      run: () => true,
      isRoot: false,
      log: quiet,
    });
    expect(outcome).toEqual({ ok: false, message: FIREFOX_HINT });
    expect(FIREFOX_HINT).not.toContain("\n");
  });
});

describe("scripts/ensure-browser.mjs on a machine with no browser", () => {
  // A PATH with no browser, the download caches empty, the download hosts a closed local port,
  // and a stub apt-get that "installs" what it is asked for into the PATH.
  for (const { browsers, installs, hint } of [
    { browsers: ["chromium"], installs: ["chromium"], hint: INSTALL_HINT },
    { browsers: [], installs: ["chromium", "firefox-esr"], hint: INSTALL_HINT },
    { browsers: ["firefox"], installs: ["firefox-esr"], hint: FIREFOX_HINT },
  ]) {
    it(`provisions ${browsers.join(" ") || "both"} through the stubbed installer, or stops at once with the hint`, () => {
      const dir = mkdtempSync(join(tmpdir(), "raytri-browser-"));
      const bin = join(dir, "bin");
      mkdirSync(bin);
      const fake = (name: string) => `printf '#!/bin/sh\\n' > "${bin}/${name}"; /bin/chmod +x "${bin}/${name}"`;
      writeFileSync(
        join(bin, "apt-get"),
        `#!/bin/sh\necho "$@" >> "${dir}/apt.log"\ncase "$*" in *install*)\n` +
          installs.map((name) => `case "$*" in *${name}*) ${fake(name)};; esac\n`).join("") +
          `case "$*" in *xvfb*) ${fake("xvfb-run")};; esac;;\nesac\n`,
      );
      chmodSync(join(bin, "apt-get"), 0o755);
      const started = Date.now();
      const result = spawnSync(process.execPath, ["scripts/ensure-browser.mjs", ...browsers], {
        encoding: "utf8",
        env: {
          PATH: bin,
          HOME: dir,
          PLAYWRIGHT_BROWSERS_PATH: join(dir, "ms-playwright"),
          PLAYWRIGHT_DOWNLOAD_HOST: "http://127.0.0.1:9",
          FIREFOX_DOWNLOAD_HOST: "http://127.0.0.1:9",
        },
      });
      expect(Date.now() - started).toBeLessThan(20_000); // no hanging on an unreachable host
      const rootOnDebian = process.getuid?.() === 0 && existsSync("/etc/debian_version");
      if (rootOnDebian) {
        expect(result.stderr).toBe("");
        expect(result.status).toBe(0);
        for (const name of installs) {
          expect(result.stdout).toContain(`browser: installed (apt-get): ${bin}/${name}`);
          expect(existsSync(join(bin, name))).toBe(true);
        }
        // One apt-get update, however many browsers it installs.
        const log = readFileSync(join(dir, "apt.log"), "utf8").trim().split("\n");
        expect(log.filter((line) => line.startsWith("update"))).toHaveLength(1);
      } else {
        expect(result.status).toBe(1);
        expect(result.stderr.trim().split("\n")).toEqual([`npm test: ${hint}`]);
      }
    });
  }
});
