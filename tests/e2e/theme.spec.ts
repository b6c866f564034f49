// Themes: the Theme button cycles auto → light → dark; the panels, the TeX inside them and the 3D
// view all take the theme's colours (state/palette.ts), and the choice is kept in the link.
import { expect, test, type Page } from "./test";
import { THEMES, type ThemeName } from "../../web/src/state/palette";
import { openApp, pageErrors, settledScene } from "./app";

test.afterEach(({ page }) => expect(pageErrors(page)).toEqual([]));

const rgb = (hex: string) =>
  `rgb(${parseInt(hex.slice(1, 3), 16)}, ${parseInt(hex.slice(3, 5), 16)}, ${parseInt(hex.slice(5, 7), 16)})`;

/** The colour KaTeX shows for the first \vec{r} in the system panel, and the view's r label. */
const colours = (page: Page) =>
  page.evaluate(() => {
    const tex = document.querySelector<HTMLElement>(".katex .c-r");
    const label = document.querySelector<HTMLElement>('[data-label="r"]');
    const canvasBg = getComputedStyle(document.body).backgroundColor;
    return { tex: tex && getComputedStyle(tex).color, label: label && getComputedStyle(label).color, canvasBg };
  });

test("the Theme button switches the page, the TeX and the view to dark and back", async ({ page }) => {
  await page.emulateMedia({ colorScheme: "light" });
  await openApp(page);
  await settledScene(page);
  expect(await colours(page)).toMatchObject({ tex: rgb("#c2410c"), label: rgb("#c2410c") });

  await page.getByTestId("theme-toggle").click(); // auto → light
  await expect(page.getByTestId("theme-toggle")).toHaveText("Theme: light");
  await page.getByTestId("theme-toggle").click(); // light → dark
  await expect(page.locator("html")).toHaveAttribute("data-theme", "dark");
  await expect(page.getByTestId("view")).toHaveAttribute("data-theme", "dark");
  await expect.poll(() => colours(page)).toMatchObject({ tex: rgb("#fb923c"), label: rgb("#fb923c") });
  await expect.poll(() => page.evaluate(() => location.hash)).toContain("theme=dark");
  // the 3D view's background is the dark theme's, read back from the WebGL canvas
  const pixel = await page.evaluate(() => {
    const w = window as unknown as { __raytri: { view: { capture(): { canvas: HTMLCanvasElement } } } };
    const { canvas } = w.__raytri.view.capture();
    const c = document.createElement("canvas");
    [c.width, c.height] = [canvas.width, canvas.height];
    const ctx = c.getContext("2d")!;
    ctx.drawImage(canvas, 0, 0);
    return [...ctx.getImageData(canvas.width - 3, 3, 1, 1).data.slice(0, 3)];
  });
  expect(Math.max(...pixel)).toBeLessThan(60); // near #0b1120, not the light #f8fafc

  await page.getByTestId("theme-toggle").click(); // dark → auto (light system)
  await expect(page.locator("html")).toHaveAttribute("data-theme", "light");
  await expect.poll(() => colours(page)).toMatchObject({ tex: rgb("#c2410c") });
});

test("with no choice the page follows prefers-color-scheme", async ({ page }) => {
  await page.emulateMedia({ colorScheme: "dark" });
  await openApp(page);
  await expect(page.locator("html")).toHaveAttribute("data-theme", "dark");
  await page.emulateMedia({ colorScheme: "light" });
  await expect(page.locator("html")).toHaveAttribute("data-theme", "light");
});

test("the walkthrough's coloured symbols follow the theme too (P stays readable in dark)", async ({ page }) => {
  await openApp(page, "#theme=dark&step=11");
  const symbolColour = (name: string) =>
    page
      .locator("#walkthrough-panel .wt-symbol")
      .filter({ hasText: new RegExp(`^${name}$`) })
      .first()
      .evaluate((el) => getComputedStyle(el).color);
  expect(await symbolColour("P")).toBe(rgb("#f1f5f9")); // the dark theme's P, not the light one's
});

/** The colours the (u, v) inset, the walkthrough's ✓ marks, the view's labels and its lines show. */
const shown = (page: Page) =>
  page.evaluate(() => {
    const css = (selector: string, property: "stroke" | "fill" | "color") => {
      const el = document.querySelector(selector);
      return el && getComputedStyle(el)[property];
    };
    const view = (window as unknown as { __raytri: { view: { drawnColor(name: string): string | null } } }).__raytri
      .view;
    return {
      uAxis: css(".uv-edge-u", "stroke"),
      vAxis: css(".uv-edge-v", "stroke"),
      dot: css('[data-testid="uv-dot"]', "fill"),
      tick: css("#walkthrough-panel .katex .c-ok", "color"),
      axisLabel: css('[data-label="x"]', "color"),
      grid: ["grid-major", "grid-minor", "axes", "guide-axis-x", "guide-drop", "handle-P"].map((n) =>
        view.drawnColor(n),
      ),
    };
  });

const expected = (theme: ThemeName) => {
  const { quantities: q, page, grid, guide } = THEMES[theme];
  return {
    uAxis: rgb(q.e12),
    vAxis: rgb(q.e13),
    dot: rgb(q.point),
    tick: rgb(page.ok),
    axisLabel: rgb(page.muted),
    grid: [grid.major, grid.minor, grid.axes, guide.axis, guide.drop, q.P],
  };
};

for (const [theme, hash] of [
  ["dark", "#theme=dark&step=11"],
  ["light", "#theme=light&step=11"],
  ["contrast", "#present=1&step=11"],
] as const) {
  test(`in the ${theme} theme the (u, v) inset, the ✓ marks, the grid and the guide lines take its palette`, async ({
    page,
  }) => {
    await openApp(page, hash);
    await settledScene(page);
    await expect(page.locator("html")).toHaveAttribute("data-theme", theme);
    await expect(page.locator("#walkthrough-panel .katex .c-ok")).toHaveCount(3); // the default scene is inside
    await expect.poll(() => shown(page)).toEqual(expected(theme));
  });
}

test("switching the theme recolours the view's grid and guide lines and the inset without a reload", async ({
  page,
}) => {
  await page.emulateMedia({ colorScheme: "light" });
  await openApp(page, "#step=11");
  await settledScene(page);
  await expect.poll(() => shown(page)).toEqual(expected("light"));
  await page.getByTestId("theme-toggle").click(); // auto → light
  await page.getByTestId("theme-toggle").click(); // light → dark
  await expect.poll(() => shown(page)).toEqual(expected("dark"));
});
