// Real input: pointer drags in the 3D view, the keyboard, typed coordinates.
import { expect, test, type Page } from "./test";
import {
  currentScene,
  expectPythonMatches,
  numbers,
  openApp,
  pageErrors,
  settledScene,
  type Vec3,
  screen,
} from "./app";

test.afterEach(({ page }) => expect(pageErrors(page)).toEqual([]));

type Handle = "v1" | "v2" | "v3" | "P" | "r";
async function drag(page: Page, name: Handle, dx: number, dy: number, steps = 12): Promise<void> {
  const start = await screen(page, name);
  await page.mouse.move(start.x, start.y);
  await page.mouse.down();
  for (let i = 1; i <= steps; i++) await page.mouse.move(start.x + (dx * i) / steps, start.y + (dy * i) / steps);
  await page.mouse.up();
}

test("dragging a vertex with the mouse moves it and Python's α, u, v follow", async ({ page }) => {
  await openApp(page);
  await settledScene(page);
  const before = await numbers(page);
  const v2Before = (await currentScene(page)).v2;
  await drag(page, "v2", 80, -40);
  const after = await currentScene(page);
  expect(after.v2).not.toEqual(v2Before);
  expect(after.v1).toEqual([0, 0, 0]); // only the dragged handle moved
  await expectPythonMatches(page);
  expect(await numbers(page)).not.toEqual(before);
});

test("dragging the handle under the cursor keeps it under the cursor", async ({ page }) => {
  await openApp(page);
  const start = await screen(page, "v3");
  await drag(page, "v3", -60, 30);
  const end = await screen(page, "v3");
  expect(Math.hypot(end.x - (start.x - 60), end.y - (start.y + 30))).toBeLessThan(2);
});

test("Shift+drag moves a handle in depth, along the view direction", async ({ page }) => {
  await openApp(page);
  const before = (await currentScene(page)).P;
  const view = await page.evaluate(() =>
    (window as unknown as { __raytri: { view: { viewDirection(): Vec3 } } }).__raytri.view.viewDirection(),
  );
  await page.keyboard.down("Shift");
  await drag(page, "P", 0, -80);
  await page.keyboard.up("Shift");
  const after = (await currentScene(page)).P;
  const moved: Vec3 = [after[0] - before[0], after[1] - before[1], after[2] - before[2]];
  const length = Math.hypot(...moved);
  expect(length).toBeGreaterThan(0.05);
  const along = Math.abs(moved[0] * view[0] + moved[1] * view[1] + moved[2] * view[2]) / length;
  expect(along).toBeGreaterThan(0.999); // the move is along the line of sight
  await expectPythonMatches(page);
});

test("dragging the ray's tip changes r; dragging P carries the ray along", async ({ page }) => {
  await openApp(page);
  const s0 = await currentScene(page);
  await drag(page, "r", 40, 0);
  const s1 = await currentScene(page);
  expect(s1.r).not.toEqual(s0.r);
  expect(s1.P).toEqual(s0.P);
  await drag(page, "P", 0, 40);
  const s2 = await currentScene(page);
  expect(s2.P).not.toEqual(s1.P);
  expect(s2.r).toEqual(s1.r);
  await expectPythonMatches(page);
});

test("dragging the background orbits the camera and moves no handle", async ({ page }) => {
  await openApp(page);
  const s0 = await currentScene(page);
  const p0 = await screen(page, "v1");
  const box = (await page.locator("#stage canvas").first().boundingBox())!;
  await page.mouse.move(box.x + 20, box.y + box.height - 20);
  await page.mouse.down();
  await page.mouse.move(box.x + 120, box.y + box.height - 40, { steps: 10 });
  await page.mouse.up();
  expect(await currentScene(page)).toEqual(s0);
  const p1 = await screen(page, "v1");
  expect(Math.hypot(p1.x - p0.x, p1.y - p0.y)).toBeGreaterThan(5);
});

test("a focused handle moves with the arrow keys, Alt for depth, Shift for big steps", async ({ page }) => {
  await openApp(page);
  await page.getByTestId("handle-P").focus();
  await page.keyboard.press("ArrowRight");
  await page.keyboard.press("ArrowRight");
  await page.keyboard.press("Alt+ArrowDown");
  await page.keyboard.press("Shift+ArrowUp");
  expect((await currentScene(page)).P).toEqual([0.7, 1.5, 1.4]);
  await expectPythonMatches(page);
});

test("typing an exact coordinate sets it; a bad one is refused and nothing is lost", async ({ page }) => {
  await openApp(page);
  const x = page.getByTestId("input-v2-x");
  await x.fill("3.5");
  await x.press("Enter");
  expect((await currentScene(page)).v2).toEqual([3.5, 0, 0]);
  await expectPythonMatches(page);
  await x.fill("abc");
  await x.press("Enter");
  await expect(page.getByRole("alert").filter({ hasText: "not a finite number" })).toBeVisible();
  await expect(x).toHaveAttribute("aria-invalid", "true");
  expect((await currentScene(page)).v2).toEqual([3.5, 0, 0]);
  await page.getByTestId("input-v2-y").focus();
  await expect(x).toHaveValue("3.5");
});

test("the scene can be dragged before Python has loaded, and Python then answers the latest scene", async ({
  page,
}) => {
  // Hold back the runtime's wasm so Python is still loading while we drag.
  let release!: () => void;
  const held = new Promise<void>((resolve) => (release = resolve));
  await page.route("**/pyodide.asm.wasm", async (route) => {
    await held;
    await route.continue();
  });
  await page.goto("./");
  await expect(page.getByTestId("engine")).toHaveAttribute("data-state", "loading");
  await expect(page.getByTestId("verdict")).toHaveAttribute("data-value", "");
  await page.waitForFunction(() => (window as unknown as { __raytri?: { view?: unknown } }).__raytri?.view);
  const before = (await currentScene(page)).v1;
  await drag(page, "v1", -50, 20);
  expect((await currentScene(page)).v1).not.toEqual(before);
  await expect(page.getByTestId("engine")).toHaveAttribute("data-state", "loading");
  release();
  await expect(page.getByTestId("engine")).toHaveAttribute("data-state", "ready", { timeout: 60_000 });
  await expectPythonMatches(page);
});
