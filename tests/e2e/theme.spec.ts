// Themes: the Theme button cycles auto → light → dark; the panels, the TeX inside them and the 3D
// view all take the theme's colours (state/palette.ts), and the choice is kept in the link.
import { expect, test, type Page } from "./test";
import { openApp, pageErrors, settledScene } from "./app";

test.afterEach(({ page }) => expect(pageErrors(page)).toEqual([]));

const rgb = (hex: string) =>
  `rgb(${parseInt(hex.slice(1, 3), 16)}, ${parseInt(hex.slice(3, 5), 16)}, ${parseInt(hex.slice(5, 7), 16)})`;

/** The colour KaTeX shows for the first \vec{r} in the system panel, and the view's r label. */
const colours = (page: Page) =>
  page.evaluate(() => {
    const tex = document.querySelector<HTMLElement>('.katex [style*="color:#c2410c"]');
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
  await openApp(page, "#theme=dark&step=9");
  const symbolColour = (name: string) =>
    page
      .locator("#walkthrough-panel .wt-symbol")
      .filter({ hasText: new RegExp(`^${name}$`) })
      .first()
      .evaluate((el) => getComputedStyle(el).color);
  expect(await symbolColour("P")).toBe(rgb("#f1f5f9")); // the dark theme's P, not the light one's
});
