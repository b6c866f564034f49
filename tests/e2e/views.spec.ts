// The face-on camera and the (u, v) inset: one thing seen two ways.
import { expect, test, type Page } from "./test";
import { currentScene, expectPythonMatches, openApp, pageErrors, settledScene, value, type Vec3 } from "./app";

test.afterEach(({ page }) => expect(pageErrors(page)).toEqual([]));

const viewDirection = (page: Page) =>
  page.evaluate(() =>
    (window as unknown as { __raytri: { view: { viewDirection(): Vec3 } } }).__raytri.view.viewDirection(),
  );

test("'Look straight on' turns the camera to look along −n, and back", async ({ page }) => {
  // A tilted triangle, so −n is no axis.
  await openApp(page, "#v1=0,0,0&v2=2,0,1&v3=0,2,0.5&P=0.5,0.5,2&r=0,0,-1");
  await settledScene(page);
  const before = await viewDirection(page);
  // Python's n = e12 × e13, from the answer the page holds; by hand: (−2, −1, 4).
  const normal = await page.evaluate(
    () =>
      (window as unknown as { __raytri: { store: { result: { value: { intersect: { normal: Vec3 } } } } } }).__raytri
        .store.result.value.intersect.normal,
  );
  expect(normal).toEqual([-2, -1, 4]);
  const len = Math.hypot(...normal);
  const minusN = normal.map((x) => -x / len);
  await page.getByTestId("face-on").click();
  await expect(page.getByTestId("face-on")).toHaveAttribute("data-state", "face-on");
  const dir = await viewDirection(page);
  const dot = dir[0] * minusN[0]! + dir[1] * minusN[1]! + dir[2] * minusN[2]!;
  expect(dot).toBeGreaterThan(0.9999);
  await page.getByTestId("face-on").click();
  await expect(page.getByTestId("face-on")).toHaveAttribute("data-state", "free");
  const back = await viewDirection(page);
  expect(Math.hypot(back[0] - before[0], back[1] - before[1], back[2] - before[2])).toBeLessThan(1e-6);
});

test("dragging the (u, v) dot moves P parallel to the plane and Python's u, v follow", async ({ page }) => {
  await openApp(page);
  await settledScene(page);
  const dot = page.getByTestId("uv-dot");
  const u0 = Number(await dot.getAttribute("data-u"));
  const v0 = Number(await dot.getAttribute("data-v"));
  const before = await currentScene(page);
  const box = (await dot.boundingBox())!;
  const svgBox = (await page.locator(".uv-svg").boundingBox())!;
  const x = box.x + box.width / 2;
  const y = box.y + box.height / 2;
  // The inset shows 2.5 units of u across its drawing width (240 of 276 viewBox units).
  const perU = (svgBox.width * 240) / 276 / 2.5;
  await page.mouse.move(x, y);
  await page.mouse.down();
  for (let i = 1; i <= 10; i++) await page.mouse.move(x + (0.4 * perU * i) / 10, y - (0.2 * perU * i) / 10);
  await page.mouse.up();
  const after = await settledScene(page);
  expect(after.r).toEqual(before.r); // r kept
  expect(after.P[2]).toBe(before.P[2]); // parallel to the plane z = 0
  await expectPythonMatches(page);
  const u = (await value(page, "u")) as number;
  const v = (await value(page, "v")) as number;
  expect(u - u0).toBeGreaterThan(0.35);
  expect(u - u0).toBeLessThan(0.45);
  expect(v - v0).toBeGreaterThan(0.15);
  expect(v - v0).toBeLessThan(0.25);
  // The dot shows Python's new (u, v).
  await expect(dot).toHaveAttribute("data-u", String(u));
});

test("in a 2e-6 scene the (u, v) dot and the arrow keys move P by the scene's own scale", async ({ page }) => {
  await openApp(page, "#v1=0,0,0&v2=2e-6,0,0&v3=0,2e-6,0&P=5e-7,5e-7,1.5e-6&r=1e-7,1e-7,-1e-6");
  await settledScene(page);
  const dot = page.getByTestId("uv-dot");
  const box = (await dot.boundingBox())!;
  const [x, y] = [box.x + box.width / 2, box.y + box.height / 2];
  await page.mouse.move(x, y);
  await page.mouse.down();
  for (let i = 1; i <= 4; i++) await page.mouse.move(x + 3 * i, y);
  await page.mouse.up();
  const dragged = await settledScene(page);
  expect(dragged.P[0]).toBeGreaterThan(5e-7); // moved right along e12, not snapped to 0
  expect(dragged.P[0]).toBeLessThan(1e-6);
  expect(dragged.P[1]).toBe(5e-7); // untouched coordinates keep their exact value
  expect(dragged.P[2]).toBe(1.5e-6);
  await page.getByTestId("handle-P").focus();
  await page.keyboard.press("ArrowUp");
  const keyed = await settledScene(page);
  expect(keyed.P[1]).toBeCloseTo(6e-7, 15); // a step of 1e-7: a tenth of the scene's decade
  expect(keyed.P[0]).toBe(dragged.P[0]);
});
