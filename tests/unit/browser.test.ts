// `npm test` finds or installs the page tests' browser (scripts/chromium.mjs): the finder's order,
// each install path with a stubbed installer, and the one-line stop when nothing can be installed.
import { spawnSync } from "node:child_process";
import { chmodSync, existsSync, mkdirSync, mkdtempSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { describe, expect, it } from "vitest";
import { ensureBrowser, findChromium, INSTALL_HINT } from "../../scripts/chromium.mjs";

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

describe("scripts/ensure-browser.mjs on a machine with no browser", () => {
  // A PATH with no browser, Playwright's cache empty, its download host a closed local port,
  // and a stub apt-get that "installs" a chromium into the PATH.
  it("provisions one through the stubbed installer, or stops at once with the hint", () => {
    const dir = mkdtempSync(join(tmpdir(), "raytri-browser-"));
    const bin = join(dir, "bin");
    mkdirSync(bin);
    writeFileSync(
      join(bin, "apt-get"),
      `#!/bin/sh\necho "$@" >> "${dir}/apt.log"\ncase "$*" in *install*) printf '#!/bin/sh\\n' > "${bin}/chromium"; /bin/chmod +x "${bin}/chromium";; esac\n`,
    );
    chmodSync(join(bin, "apt-get"), 0o755);
    const started = Date.now();
    const result = spawnSync(process.execPath, ["scripts/ensure-browser.mjs"], {
      encoding: "utf8",
      env: {
        PATH: bin,
        HOME: dir,
        PLAYWRIGHT_BROWSERS_PATH: join(dir, "ms-playwright"),
        PLAYWRIGHT_DOWNLOAD_HOST: "http://127.0.0.1:9",
      },
    });
    expect(Date.now() - started).toBeLessThan(15_000); // no hanging on an unreachable host
    const rootOnDebian = process.getuid?.() === 0 && existsSync("/etc/debian_version");
    if (rootOnDebian) {
      expect(result.stderr).toBe("");
      expect(result.status).toBe(0);
      expect(result.stdout).toContain(`browser: installed (apt-get): ${bin}/chromium`);
      expect(existsSync(join(bin, "chromium"))).toBe(true);
    } else {
      expect(result.status).toBe(1);
      expect(result.stderr.trim().split("\n")).toEqual([`npm test: ${INSTALL_HINT}`]);
    }
  });
});
