// The lab in Firefox, driven through WebDriver BiDi by puppeteer-core (scripts/test-firefox.mjs
// finds or installs Firefox and runs this under xvfb-run when there is no display: headless
// Firefox has no WebGL). One browser, one page for the whole file, the built dist/ served as a
// static host does. Steps run in order and share the page: start-up, distance mode, a drag, the
// Python tab, a permalink, and last a reload with the server gone (the service worker's cache).
import { readFileSync } from "node:fs";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import puppeteer, { type Browser, type Page } from "puppeteer-core";
import { serveDist } from "../../scripts/serve-dist.mjs";
import { cramer, hashOf, type Scene } from "../e2e/scene-math";

const READY_MS = 120_000; // Python's start on a busy machine, Pyodide and numpy from a cold cache
const WAIT_MS = 60_000;

let browser: Browser;
let page: Page;
let server: { url: string; close: () => Promise<void> };
const errors: string[] = [];
const started = Date.now();

/** Logs how long each step took, so a slow run says where its time went. */
const step = (name: string) => {
  const t0 = Date.now();
  return () => console.log(`firefox: ${name} ${((Date.now() - t0) / 1000).toFixed(1)} s`);
};

const attr = (testid: string, name: string) =>
  page.$eval(`[data-testid="${testid}"]`, (el, n) => el.getAttribute(n), name);

/** Waits until the hook `testid` has `name="value"` (a condition, never a fixed sleep). */
const waitAttr = (testid: string, name: string, value: string, timeout = WAIT_MS) =>
  page.waitForFunction(
    (t, n, v) => document.querySelector(`[data-testid="${t}"]`)?.getAttribute(n) === v,
    { timeout, polling: 100 },
    testid,
    name,
    value,
  );

/** A hook's data-value, parsed; −0 reads as 0 (numpy writes −0.0 for negated zeros). */
async function value(testid: string): Promise<unknown> {
  const raw = await attr(testid, "data-value");
  if (raw === null || raw === "") return null;
  return JSON.parse(raw, (_key, x: unknown) => (typeof x === "number" && x === 0 ? 0 : x));
}

const currentScene = () =>
  page.evaluate(
    () => (window as unknown as { __raytri: { store: { scene: { value: Scene } } } }).__raytri.store.scene.value,
  );

/** Waits until the panels show Python's answer for the scene the store holds, then returns it. */
async function settledScene(): Promise<Scene> {
  await page.waitForFunction(
    () => {
      const verdict = document.querySelector('[data-testid="verdict"]');
      const hooks = (window as unknown as { __raytri?: { store: { scene: { value: unknown } } } }).__raytri;
      return (
        verdict?.getAttribute("data-current") === "true" &&
        hooks !== undefined &&
        verdict.getAttribute("data-scene") === JSON.stringify(hooks.store.scene.value)
      );
    },
    { timeout: WAIT_MS, polling: 100 },
  );
  return currentScene();
}

const numbers = async () => ({
  alpha: (await value("alpha")) as number,
  u: (await value("u")) as number,
  v: (await value("v")) as number,
});

/** α, u, v on the page are Python's answer to the current scene (checked by Cramer's rule). */
async function expectPythonMatches(): Promise<{ alpha: number; u: number; v: number }> {
  const expected = cramer(await settledScene());
  const got = await numbers();
  for (const key of ["alpha", "u", "v"] as const) {
    expect(Math.abs(got[key] - expected[key])).toBeLessThanOrEqual(1e-9 * Math.max(1, Math.abs(expected[key])));
  }
  return got;
}

async function open(hash = ""): Promise<void> {
  await page.goto(`${server.url}${hash}`);
  await waitAttr("engine", "data-state", "ready", READY_MS);
}

/** Which view the page drew: the three.js canvas, or the flat SVG where WebGL is missing. */
const flatView = async () => (await page.$('[data-testid="view-fallback"]')) !== null;

beforeAll(async () => {
  const executablePath = process.env.FIREFOX_PATH;
  if (!executablePath) throw new Error("run through `npm run test:firefox` (it finds Firefox and sets FIREFOX_PATH)");
  const done = step("launch");
  server = await serveDist({ port: Number(process.env.E2E_FIREFOX_PORT ?? 0) });
  browser = await puppeteer.launch({
    browser: "firefox",
    executablePath,
    // Under xvfb-run (or a desktop) Firefox gets WebGL; headless it has none.
    headless: !process.env.DISPLAY,
    defaultViewport: { width: 1280, height: 800 },
    protocolTimeout: 180_000,
  });
  page = (await browser.pages())[0] ?? (await browser.newPage());
  page.setDefaultTimeout(WAIT_MS);
  page.on("pageerror", (err) => errors.push(String(err)));
  // The page's test hooks (window.__raytri) exist only behind this flag.
  await page.evaluateOnNewDocument(() => Object.assign(window, { __raytriHooks: true }));
  console.log(`firefox: ${await browser.version()}, ${process.env.DISPLAY ? "on a display" : "headless"}`);
  done();
}, 180_000);

afterAll(async () => {
  await browser?.close();
  await server?.close();
  console.log(`firefox: suite took ${((Date.now() - started) / 1000).toFixed(1)} s`);
});

describe("the lab in Firefox", () => {
  it("starts: Python answers the default scene with the lecture's α, u, v", async () => {
    const done = step("start-up");
    await open();
    const scene = await settledScene();
    expect(scene).toEqual({ v1: [0, 0, 0], v2: [2, 0, 0], v3: [0, 2, 0], P: [0.5, 0.5, 1.5], r: [0.1, 0.1, -1] });
    const fixture = JSON.parse(readFileSync("tests/fixtures/default-answer.json", "utf8")) as {
      answer: { intersect: { alpha: number; u: number; v: number } };
    };
    const got = await expectPythonMatches();
    const { alpha, u, v } = fixture.answer.intersect;
    expect(got).toEqual({ alpha, u, v });
    expect(await attr("verdict", "data-value")).toBe("inside");
    const flat = await flatView();
    console.log(`firefox: the page shows ${flat ? "the flat SVG view (no WebGL)" : "the 3D view (WebGL)"}`);
    // Under a display Firefox has WebGL, and the lab must use it.
    if (process.env.DISPLAY) expect(flat).toBe(false);
    done();
  });

  it("distance mode shows Python's distance, closest point and region", async () => {
    const done = step("distance mode");
    await page.click('[data-testid="mode-distance"]');
    await waitAttr("region", "data-value", "face");
    await settledScene();
    expect(await value("distance")).toBe(1.5);
    expect(await value("closest")).toEqual([0.5, 0.5, 0]);
    expect(await value("foot")).toEqual([0.5, 0.5, 0]);
    expect(await page.evaluate(() => location.hash)).toContain("mode=distance");
    await page.click('[data-testid="mode-ray"]');
    await waitAttr("verdict", "data-value", "inside");
    done();
  });

  it("a real pointer drag of a handle moves it, and Python's α, u, v follow", async () => {
    const done = step("drag");
    const before = await currentScene();
    const numbersBefore = await numbers();
    // Where v3 is on screen: the 3D view's projection, or its circle in the flat drawing.
    const start = (await flatView())
      ? await page.$eval('[data-testid="flat-face-v3"]', (el) => {
          const box = el.getBoundingClientRect();
          return { x: box.x + box.width / 2, y: box.y + box.height / 2 };
        })
      : await page.evaluate(() =>
          (
            window as unknown as { __raytri: { view: { screenPosition(n: string): { x: number; y: number } } } }
          ).__raytri.view.screenPosition("v3"),
        );
    await page.mouse.move(start.x, start.y);
    await page.mouse.down();
    for (let i = 1; i <= 12; i++) await page.mouse.move(start.x - 5 * i, start.y + 2.5 * i);
    await page.mouse.up();
    await page.waitForFunction(
      (v3) =>
        JSON.stringify(
          (window as unknown as { __raytri: { store: { scene: { value: Scene } } } }).__raytri.store.scene.value.v3,
        ) !== v3,
      { timeout: WAIT_MS, polling: 100 },
      JSON.stringify(before.v3),
    );
    const after = await currentScene();
    expect(after.v3).not.toEqual(before.v3);
    expect(after.v1).toEqual(before.v1); // only the dragged handle moved
    expect(after.P).toEqual(before.P);
    expect(await expectPythonMatches()).not.toEqual(numbersBefore);
    done();
  });

  it("the Python tab: an edited solver runs and changes the answer; Reset restores it", async () => {
    const done = step("Python tab");
    await page.click('[data-testid="tab-python"]');
    await waitAttr("python-status", "data-state", "shipped");
    await page.click('.py-files [data-file="intersect.py"]');
    // The first line, not the editor's middle: that may lie outside the scrolled panel.
    await page.click(".cm-content .cm-line");
    await page.keyboard.down("Control");
    await page.keyboard.press("KeyA");
    await page.keyboard.up("Control");
    // Typed over the selection as one insertion (no auto-indent or bracket closing).
    const edited =
      readFileSync("py/raytri/intersect.py", "utf8") +
      "\n\n_shipped = intersect\n\n\ndef intersect(*args):\n    import dataclasses\n    return dataclasses.replace(_shipped(*args), status='outside')\n";
    await page.evaluate((text) => document.execCommand("insertText", false, text), edited);
    await page.click('[data-testid="python-run"]');
    await waitAttr("python-status", "data-state", "edited");
    await waitAttr("verdict", "data-value", "outside");
    await page.click('[data-testid="python-reset"]');
    await page.click('[data-testid="python-reset-confirm"]');
    await waitAttr("python-status", "data-state", "shipped");
    await waitAttr("verdict", "data-value", "inside");
    await expectPythonMatches();
    done();
  });

  it("a permalink opens its scene, and Python answers it", async () => {
    const done = step("permalink");
    const scene: Scene = { v1: [1, 0, 0], v2: [0, 3, 0], v3: [0, 0, 2], P: [2, 2, 2], r: [-1, -1, -1] };
    // The first load's service worker has precached everything by now (the offline step needs it).
    await page.waitForFunction(() => document.documentElement.dataset.offline === "ready", {
      timeout: READY_MS,
      polling: 250,
    });
    await page.goto("about:blank");
    await open(hashOf(scene));
    expect(await settledScene()).toEqual(scene);
    const got = await expectPythonMatches();
    // A crossing well inside the triangle, in front of P.
    expect(got.alpha).toBeGreaterThan(0);
    expect(await attr("verdict", "data-value")).toBe("inside");
    done();
  });

  it("offline: with the server gone, a reload starts Python from the service worker's cache", async () => {
    const done = step("offline reload");
    // The page the permalink loaded is the service worker's.
    await page.waitForFunction(() => navigator.serviceWorker.controller !== null, { timeout: WAIT_MS, polling: 250 });
    const scene = await currentScene();
    await server.close();
    await page.reload();
    await waitAttr("engine", "data-state", "ready", READY_MS);
    expect(await settledScene()).toEqual(scene);
    await expectPythonMatches();
    // Nothing listens any more: what the page gets, it gets from the cache.
    expect(await page.evaluate(async () => (await fetch("./index.html")).ok)).toBe(true);
    await expect(fetch(server.url)).rejects.toThrow();
    done();
  });

  it("no uncaught error reached the page", () => {
    expect(errors).toEqual([]);
  });
});
