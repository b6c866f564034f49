// Keeping a drag cheap without losing what the page says: the equations follow the drag by
// rewriting their numbers in place, "updating…" appears only when Python's answer is really
// late, and a software renderer draws coarser only while something moves.
import { expect, test, type Page } from "./test";
import { currentScene, openApp, pageErrors, settledScene, value, screen } from "./app";

test.afterEach(({ page }) => expect(pageErrors(page)).toEqual([]));

type Hook = {
  __raytri: {
    view: {
      screenPosition(n: string): { x: number; y: number };
      quality: { software: boolean; renderer: string; restRatio: number; movingRatio: number };
    };
    solver: { killWorkerForTest(): void };
  };
};
const hook = (page: Page) => page.evaluate(() => (window as unknown as Hook).__raytri.view.quality);
const bufferWidth = (page: Page) =>
  page
    .locator("#stage canvas")
    .first()
    .evaluate((c: HTMLCanvasElement) => c.width);
const cssWidth = (page: Page) =>
  page
    .locator("#stage canvas")
    .first()
    .evaluate((c: HTMLCanvasElement) => c.getBoundingClientRect().width);

test("during a drag the matrix's numbers are rewritten in place, and end as Python's numbers", async ({ page }) => {
  await openApp(page);
  await settledScene(page);
  const matrix = page.getByTestId("matrix");
  // Mark the rendered equation: a rebuilt one would be a new element without the mark.
  await matrix.locator(".katex-html").evaluate((el) => ((el as HTMLElement).dataset.mark = "before drag"));
  const start = await screen(page, "v2");
  await page.mouse.move(start.x, start.y);
  await page.mouse.down();
  await page.keyboard.press("x"); // along the x axis: e12 = (x, 0, 0) keeps its signs
  for (let i = 1; i <= 20; i++) {
    await page.mouse.move(start.x + 3 * i, start.y);
    const mid = await matrix.getAttribute("data-value");
    if (i === 10) expect(mid).not.toBe(null);
  }
  await page.mouse.up();
  const scene = await settledScene(page);
  expect(scene.v2[0]).toBeGreaterThan(2);
  expect(scene.v2.slice(1)).toEqual([0, 0]);
  await expect(matrix.locator(".katex-html")).toHaveAttribute("data-mark", "before drag");
  // What the equation shows is Python's matrix for the final scene: the e12 column reads v2.x.
  const m = (await value(page, "matrix")) as number[][];
  expect(m[0]![1]).toBeCloseTo(scene.v2[0], 12);
  const shown = Number(m[0]![1]!.toPrecision(4)).toString();
  await expect(matrix.locator(".katex-html")).toContainText(shown);
  await expect(matrix.locator("annotation")).toContainText(shown); // the MathML's TeX too
  await expect(matrix.locator("mtext").filter({ hasText: new RegExp(`^${shown.replace(".", "\\.")}$`) })).toHaveCount(
    1,
  );
});

test("'updating…' appears only once Python's answer is late, and goes when it arrives", async ({ page }) => {
  test.setTimeout(120_000);
  await openApp(page);
  await settledScene(page);
  const solution = page.locator("#solution-panel");
  await expect(solution).not.toHaveClass(/stale/);
  await page.evaluate(() => (window as unknown as Hook).__raytri.solver.killWorkerForTest());
  const x = page.getByTestId("input-P-x");
  await x.fill("0.7");
  await x.press("Enter");
  // Python is restarting, so the answer on screen is for the old P: marked, with its word.
  await expect(solution).toHaveClass(/stale/);
  await expect(solution.locator(".updating")).toHaveCSS("opacity", "1");
  await expect(page.getByTestId("verdict")).toHaveAttribute("data-current", "false");
  await expect(page.getByTestId("engine")).toHaveAttribute("data-state", "ready", { timeout: 60_000 });
  expect((await settledScene(page)).P[0]).toBe(0.7);
  await expect(solution).not.toHaveClass(/stale/);
  expect((await currentScene(page)).P[0]).toBe(0.7);
});

test("the view draws at its moving resolution only while a handle is dragged", async ({ page }) => {
  await openApp(page);
  await settledScene(page);
  const quality = await hook(page);
  // This machine's renderer decides the ratios (CI has no GPU: SwiftShader, software).
  expect(quality.software).toBe(/SwiftShader|llvmpipe|software/i.test(quality.renderer));
  const css = await cssWidth(page);
  expect(await bufferWidth(page)).toBe(Math.round(css * quality.restRatio));
  const start = await screen(page, "P");
  await page.mouse.move(start.x, start.y);
  await page.mouse.down();
  await page.mouse.move(start.x + 10, start.y - 10, { steps: 3 });
  expect(await bufferWidth(page)).toBe(Math.round(css * quality.movingRatio));
  await page.mouse.up();
  expect(await bufferWidth(page)).toBe(Math.round(css * quality.restRatio));
  // Still drawn: the handle is where the projection says, and the picture is not blank.
  const pixels = await page.evaluate(() => {
    const { canvas } = (
      window as unknown as { __raytri: { view: { capture(): { canvas: HTMLCanvasElement } } } }
    ).__raytri.view.capture();
    const c = document.createElement("canvas");
    [c.width, c.height] = [64, 64];
    const ctx = c.getContext("2d")!;
    ctx.drawImage(canvas, 0, 0, 64, 64);
    const data = ctx.getImageData(0, 0, 64, 64).data;
    const seen = new Set<number>();
    for (let i = 0; i < data.length; i += 4) seen.add((data[i]! << 16) | (data[i + 1]! << 8) | data[i + 2]!);
    return seen.size;
  });
  expect(pixels).toBeGreaterThan(20);
});
