// The ray fan (mode=fan): N rays solved in one numpy call, hits and misses coloured by the test
// that failed, a legend in words, N adjustable, interactive while dragging at N = 10,000.
import { expect, test, type Page } from "./test";
import { currentScene, openApp, pageErrors, type Scene } from "./app";

test.afterEach(({ page }) => expect(pageErrors(page)).toEqual([]));

type Fan = {
  scene: Scene;
  count: number;
  u: Float64Array;
  v: Float64Array;
  code: Uint8Array;
  point: Float32Array;
  behind: Uint8Array;
};
type Raytri = {
  __raytri: { store: { fan: { value: Fan | null } }; view: { screenPosition(n: string): { x: number; y: number } } };
};

/** Waits until the legend shows Python's fan for the scene and N on screen. */
async function settledFan(page: Page, count: number): Promise<void> {
  const legend = page.getByTestId("fan");
  await expect(legend).toHaveAttribute("data-current", "true", { timeout: 30_000 });
  await expect(legend).toHaveAttribute("data-count", String(count));
  expect(JSON.parse((await legend.getAttribute("data-scene")) ?? "null")).toEqual(await currentScene(page));
}

const legendCounts = async (page: Page) => {
  const read = async (id: string) => Number(await page.getByTestId(`fan-${id}`).getAttribute("data-value"));
  return {
    inside: await read("inside"),
    u: await read("u-negative"),
    v: await read("v-negative"),
    sum: await read("sum-above-one"),
    parallel: await read("parallel"),
  };
};

/** Checks every ray of the fan against the lecture's tests, from the page's own arrays. */
const checkFan = (page: Page) =>
  page.evaluate(() => {
    const fan = (window as unknown as Raytri).__raytri.store.fan.value!;
    const { v1, v2, v3 } = fan.scene;
    const e12 = [v2[0] - v1[0], v2[1] - v1[1], v2[2] - v1[2]];
    const e13 = [v3[0] - v1[0], v3[1] - v1[1], v3[2] - v1[2]];
    const counts = [0, 0, 0, 0, 0, 0];
    let wrong = 0;
    let offPlane = 0;
    for (let i = 0; i < fan.count; i++) {
      const [u, v, code] = [fan.u[i]!, fan.v[i]!, fan.code[i]!];
      counts[code]!++;
      const ok =
        code === 0
          ? u >= -1e-9 && v >= -1e-9 && u + v <= 1 + 1e-9
          : code === 1
            ? u < 0
            : code === 2
              ? v < 0 && u >= -1e-9
              : code === 3
                ? u >= -1e-9 && v >= -1e-9 && (u + v > 1 || u > 1 || v > 1)
                : Number.isNaN(u);
      if (!ok) wrong++;
      if (code <= 3) {
        // The drawn point (float32) is v1 + u e12 + v e13: on the plane, at (u, v).
        for (let k = 0; k < 3; k++) {
          const expected = v1[k]! + u * e12[k]! + v * e13[k]!;
          if (Math.abs(fan.point[3 * i + k]! - expected) > 1e-4 * Math.max(1, Math.abs(expected))) offPlane++;
        }
      }
    }
    return { count: fan.count, counts, wrong, offPlane };
  });

test("fan mode: every ray's hit or miss, coloured by the failed test, counted in the legend", async ({ page }) => {
  await openApp(page, "#mode=fan&rays=2000");
  await settledFan(page, 2000);
  const legend = page.getByTestId("fan");
  await expect(legend).toContainText("hit: inside the triangle");
  await expect(legend).toContainText("miss: u < 0");
  await expect(legend).toContainText("miss: v < 0");
  await expect(legend).toContainText("miss: u + v > 1");
  const checked = await checkFan(page);
  expect(checked.wrong).toBe(0);
  expect(checked.offPlane).toBe(0);
  const shown = await legendCounts(page);
  expect([shown.inside, shown.u, shown.v, shown.sum, shown.parallel]).toEqual(checked.counts.slice(0, 5));
  // The default scene's fan covers the triangle: hits and all three kinds of miss.
  for (const n of [shown.inside, shown.u, shown.v, shown.sum]) expect(n).toBeGreaterThan(50);
  expect(shown.inside + shown.u + shown.v + shown.sum + shown.parallel).toBe(2000);
});

test("N is adjustable up to 100,000, kept in the link, and out-of-range input is refused", async ({ page }) => {
  await openApp(page, "#mode=fan&rays=500");
  await settledFan(page, 500);
  const input = page.getByTestId("fan-rays");
  await input.fill("100000");
  await input.press("Enter");
  await settledFan(page, 100_000);
  expect(page.url()).toContain("rays=100000");
  expect((await checkFan(page)).wrong).toBe(0);
  await input.fill("100001");
  await input.press("Enter");
  await expect(input).toHaveValue("100000");
  await expect(page.getByTestId("fan")).toHaveAttribute("data-count", "100000");
});

test("leaving fan mode hides the legend and the fan", async ({ page }) => {
  await openApp(page, "#mode=fan&rays=300");
  await settledFan(page, 300);
  await page.evaluate(() => (location.hash = location.hash.replace("mode=fan", "mode=ray")));
  await expect(page.getByTestId("fan")).toBeHidden();
  expect(await page.evaluate(() => (window as unknown as Raytri).__raytri.store.fan.value)).toBeNull();
});

test("at N = 10,000 dragging stays interactive and the fan follows the last scene", async ({ page }) => {
  await openApp(page, "#mode=fan&rays=10000");
  await settledFan(page, 10_000);
  const screen = () => page.evaluate(() => (window as unknown as Raytri).__raytri.view.screenPosition("v2"));
  const start = await screen();
  await page.mouse.move(start.x, start.y);
  await page.mouse.down();
  for (let i = 1; i <= 40; i++) await page.mouse.move(start.x + 2 * i, start.y - i);
  await page.mouse.up();
  const end = await screen();
  // The handle kept up with the pointer (the fan never held up the main thread's drag).
  expect(Math.hypot(end.x - (start.x + 80), end.y - (start.y - 40))).toBeLessThan(2);
  await settledFan(page, 10_000);
  expect((await checkFan(page)).wrong).toBe(0);
});

test("the fan from the mode switch, and its cone narrowed by keyboard: more of it hits", async ({ page }) => {
  await openApp(page, "#P=0.5,0.5,1.5&r=0,0,-1");
  await page.getByTestId("mode-fan").click();
  await expect(page.getByTestId("mode-fan")).toHaveAttribute("aria-pressed", "true");
  await settledFan(page, 1000);
  await expect(page.getByTestId("fan-cone-text")).toContainText("(fitted to the triangle)");
  const fitted = await legendCounts(page);
  const slider = page.getByTestId("fan-cone");
  await slider.focus();
  await page.keyboard.press("Home"); // 1°: a thin cone straight down onto (0.5, 0.5), inside
  await expect(page.getByTestId("fan-cone-text")).toHaveText(" 1°");
  await expect(page).toHaveURL(/cone=1(&|$)/);
  await settledFan(page, 1000);
  const thin = await legendCounts(page);
  expect(thin.inside).toBe(1000);
  expect(fitted.inside).toBeLessThan(1000);
  expect(await checkFan(page)).toMatchObject({ wrong: 0 });
  await page.getByTestId("fan-cone-auto").click();
  await expect(page.getByTestId("fan-cone-text")).toContainText("(fitted to the triangle)");
  await settledFan(page, 1000);
  expect(await legendCounts(page)).toEqual(fitted);
});
