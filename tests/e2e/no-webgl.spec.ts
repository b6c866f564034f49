// Without WebGL (turned off, a blocklisted GPU, a remote desktop, headless Firefox) everything
// but the 3D view works: Python, the verdict and panels, the walkthrough, the cases, the
// exercise, embedding; the view's place holds the flat SVG drawing with one line saying why.
import { chromium } from "@playwright/test";
import { expect, test, type Page } from "./test";
import { args, executablePath } from "../../scripts/chromium.mjs";
import { SUBPATH_URL } from "../../playwright.config";
import {
  currentScene,
  expectPythonMatches,
  hashOf,
  numbers,
  openApp,
  pageErrors,
  settledScene,
  type Scene,
} from "./app";

test.use({ launchOptions: { executablePath, args: [...args, "--disable-webgl", "--disable-3d-apis"] } });
test.afterEach(({ page }) => expect(pageErrors(page)).toEqual([]));

const SCENE: Scene = { v1: [0, 0, 0], v2: [3, 0.5, 0], v3: [0.5, 2.5, 1], P: [1, 0.8, 2], r: [0.05, 0.1, -1] };

const viewKind = (page: Page) =>
  page.evaluate(() => (window as unknown as { __raytri: { view: { kind: string } } }).__raytri.view.kind);

test("the page says why, and Python's verdict and α, u, v equal the WebGL page's", async ({ page }) => {
  await openApp(page, hashOf(SCENE));
  await expect(page.getByTestId("view-fallback")).toHaveText(/^3D view unavailable: this browser has WebGL turned off/);
  expect(await viewKind(page)).toBe("flat");
  await expect(page.getByTestId("flat-face-P")).toBeVisible();
  await expect(page.getByTestId("flat-side-P")).toBeVisible();
  // What needs the 3D view says so instead of failing: no camera to turn, no canvas to save.
  await expect(page.getByTestId("face-on")).toHaveCount(0);
  await expect(page.getByTestId("save-image")).toBeDisabled();
  await expectPythonMatches(page);
  const flat = { verdict: await page.getByTestId("verdict").getAttribute("data-value"), ...(await numbers(page)) };

  // The same permalink in a browser with WebGL: the very same answer.
  const normal = await chromium.launch({ executablePath, args });
  try {
    const context = await normal.newContext({ serviceWorkers: "block", baseURL: test.info().project.use.baseURL });
    await context.addInitScript(() => Object.assign(window, { __raytriHooks: true }));
    const other = await context.newPage();
    await openApp(other, hashOf(SCENE));
    await settledScene(other);
    expect(await viewKind(other)).toBe("3d");
    await expect(other.getByTestId("view-fallback")).toHaveCount(0);
    const webgl = { verdict: await other.getByTestId("verdict").getAttribute("data-value"), ...(await numbers(other)) };
    expect(flat).toEqual(webgl);
    expect(pageErrors(other)).toEqual([]);
  } finally {
    await normal.close();
  }
});

test("dragging P in the face-on drawing moves it parallel to the plane and Python answers", async ({ page }) => {
  await openApp(page);
  await settledScene(page);
  const before = await numbers(page);
  const box = (await page.getByTestId("flat-face-P").boundingBox())!;
  const [x, y] = [box.x + box.width / 2, box.y + box.height / 2];
  await page.mouse.move(x, y);
  await page.mouse.down();
  for (let i = 1; i <= 5; i++) await page.mouse.move(x + 12 * i, y - 6 * i);
  await page.mouse.up();
  const scene = await settledScene(page);
  // The default triangle lies in z = 0 and is drawn as the x–y plane: right is +x, up is +y.
  expect(scene.P[0]).toBeGreaterThan(0.5);
  expect(scene.P[1]).toBeGreaterThan(0.5);
  expect(scene.P[2]).toBe(1.5);
  const after = await numbers(page);
  expect(after.u).toBeGreaterThan(before.u);
  expect(after.alpha).toBeCloseTo(before.alpha, 9);
  await expectPythonMatches(page);

  // A vertex too; and the side view moves P in height (α changes).
  const v2 = (await page.getByTestId("flat-face-v2").boundingBox())!;
  await page.mouse.move(v2.x + v2.width / 2, v2.y + v2.height / 2);
  await page.mouse.down();
  await page.mouse.move(v2.x + v2.width / 2 + 30, v2.y + v2.height / 2, { steps: 4 });
  await page.mouse.up();
  expect((await settledScene(page)).v2[0]).toBeGreaterThan(2);
  const side = (await page.getByTestId("flat-side-P").boundingBox())!;
  await page.mouse.move(side.x + side.width / 2, side.y + side.height / 2);
  await page.mouse.down();
  await page.mouse.move(side.x + side.width / 2, side.y + side.height / 2 - 30, { steps: 4 });
  await page.mouse.up();
  const lifted = await settledScene(page);
  expect(lifted.P[2]).toBeGreaterThan(1.5);
  expect((await numbers(page)).alpha).toBeGreaterThan(after.alpha);
  await expectPythonMatches(page);
});

test("a locked handle cannot be dragged in the flat drawing; the page says why", async ({ page }) => {
  await openApp(page, "#lock=v1,v2,v3");
  const before = await settledScene(page);
  const box = (await page.getByTestId("flat-face-v1").boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + 60, box.y - 40, { steps: 4 });
  await page.mouse.up();
  await expect(page.getByTestId("notices")).toContainText("v1 is fixed by this page");
  expect(await currentScene(page)).toEqual(before);
});

test("the walkthrough steps, a case opens, the exercise answers", async ({ page }) => {
  await openApp(page);
  await page.getByTestId("tab-walkthrough").click();
  await expect(page.getByTestId("step-counter")).toHaveText("Step 1 of 14");
  await page.keyboard.press("ArrowRight");
  await page.keyboard.press("ArrowRight");
  await page.keyboard.press("ArrowRight");
  await expect(page.getByTestId("step-title")).toHaveText("Barycentric coordinates (u, v)");
  await expect(page.getByTestId("view")).toHaveAttribute("data-focus", "e12 e13 p");

  await page.getByTestId("tab-gallery").click();
  await page.getByTestId("case-edge-hit").click();
  await settledScene(page);
  await expect(page.getByTestId("case-caption")).toHaveAttribute("data-case", "edge-hit");
  await expect(page.getByTestId("verdict")).toHaveAttribute("data-boundary", /^e(12|13|23)$/);

  await page.getByTestId("tab-exercise").click();
  await page.getByTestId("exercise-new").click();
  await settledScene(page);
  await expect(page.getByTestId("verdict")).toBeHidden();
  await expect(page.getByTestId("flat-crossing")).toHaveCount(0); // the drawing keeps the answer hidden too
  await page.getByTestId("guess-miss").click();
  await expect(page.getByTestId("exercise-reveal")).toBeVisible();
  await expect(page.getByTestId("exercise-score")).toHaveAttribute("data-value", /^[01]\/1$/);
  await expect(page.getByTestId("verdict")).toBeVisible();
});

test("embedded without WebGL, the lab still posts raytri:ready and raytri:result", async ({ page }) => {
  const app = `${test.info().project.use.baseURL}`;
  const parent = SUBPATH_URL.replace("127.0.0.1", "localhost");
  await page.goto(`${parent}embed-example.html?app=${encodeURIComponent(app)}`);
  await expect(page.getByTestId("ready")).toHaveText("Python ready", { timeout: 60_000 });
  await page.getByLabel("x").fill("0.25");
  await page.getByLabel("y").fill("1.25");
  await page.getByLabel("z").fill("2");
  await page.getByTestId("send").click();
  await expect(page.getByTestId("alpha")).toHaveAttribute("data-scene", /"P":\[0.25,1.25,2\]/);
  const received = await page.evaluate(() => (window as unknown as { __received: { type: string }[] }).__received);
  expect(received.map((m) => m.type)).toEqual(expect.arrayContaining(["raytri:ready", "raytri:result"]));
  await expect(page.frameLocator("#lab").getByTestId("view-fallback")).toBeVisible();
});

test("a renderer that throws although the probe found WebGL: the flat drawing, the rest intact", async ({ page }) => {
  // The first WebGL request (the page's probe) seems to succeed; three.js's own then gets none.
  await page.addInitScript(() => {
    const real = HTMLCanvasElement.prototype.getContext;
    let probed = false;
    HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, kind: string, ...rest: unknown[]) {
      if (kind === "webgl2" && !probed) {
        probed = true;
        return { getExtension: () => null } as unknown as RenderingContext;
      }
      return (real as (...a: unknown[]) => RenderingContext | null).call(this, kind, ...rest);
    } as typeof real;
  });
  await openApp(page);
  await expect(page.getByTestId("view-fallback")).toHaveText(/^3D view unavailable: WebGL could not start/);
  await expect(page.locator("#stage canvas")).toHaveCount(0);
  await expectPythonMatches(page);
  await page.getByTestId("mode-distance").click();
  await expect(page.getByTestId("region")).toBeVisible();
});
