// Presenter mode by keyboard alone: P toggles it, F goes fullscreen, Tab reaches every control.
import AxeBuilder from "@axe-core/playwright";
import { expect, test } from "./test";
import { openApp, pageErrors, settledScene } from "./app";

test.afterEach(({ page }) => expect(pageErrors(page)).toEqual([]));
test.use({ viewport: { width: 1920, height: 1080 } });

const html = (page: import("./test").Page) => page.locator("html");

test("P turns presenter mode on and off: editing chrome hidden, large type, high contrast, in the hash", async ({
  page,
}) => {
  await openApp(page);
  await settledScene(page);
  const verdictSize = () => page.locator(".verdict-line").evaluate((el) => parseFloat(getComputedStyle(el).fontSize));
  const normal = await verdictSize();
  await expect(page.getByTestId("input-v1-x")).toBeVisible();

  await page.keyboard.press("p");
  await expect(html(page)).toHaveAttribute("data-present", "");
  await expect(html(page)).toHaveAttribute("data-theme", "contrast");
  await expect(page.getByTestId("input-v1-x")).toBeHidden(); // the coordinates table is editing chrome
  await expect(page.getByTestId("copy-link")).toBeHidden();
  await expect(page.getByTestId("present-toggle")).toHaveText("Exit presenter (P)");
  expect(await verdictSize()).toBeGreaterThan(normal * 1.3);
  // α, u, v are readable from the back of a hall: at least 48 px on a 1080p projector
  const alphaSize = await page.getByTestId("alpha").evaluate((el) => parseFloat(getComputedStyle(el).fontSize));
  expect(alphaSize).toBeGreaterThanOrEqual(48);
  // the 3D view follows the theme
  const viewTheme = await page.evaluate(() => {
    const w = window as unknown as {
      __raytri: { view: { capture(): { root: HTMLElement } } };
    };
    return w.__raytri.view.capture().root.dataset.theme;
  });
  expect(viewTheme).toBe("contrast");
  await expect.poll(() => page.evaluate(() => location.hash)).toContain("present=1");
  await page.screenshot({ path: test.info().outputPath("present-1920x1080.png") });

  await page.keyboard.press("P");
  await expect(html(page)).not.toHaveAttribute("data-present", "");
  await expect(page.getByTestId("input-v1-x")).toBeVisible();
});

test("present=1 in the link opens presenter mode; F asks for fullscreen and F leaves it", async ({ page }) => {
  await openApp(page, "#present=1");
  await expect(html(page)).toHaveAttribute("data-present", "");
  await page.keyboard.press("f");
  await expect.poll(() => page.evaluate(() => document.fullscreenElement !== null)).toBe(true);
  await page.keyboard.press("f");
  await expect.poll(() => page.evaluate(() => document.fullscreenElement !== null)).toBe(false);
});

// Tags every control a user can Tab to with a stable probe number (the text of a panel changes as Python
// answers, and a box that scrolls is a focus stop only while it overflows), presses Tab until each was
// focused, and returns the controls never reached that are still focus stops at the end.
async function unreachedByTab(page: import("./test").Page, selector: string): Promise<string[]> {
  const count = await page.evaluate((sel) => {
    const els = [...document.querySelectorAll<HTMLElement>(sel)].filter(
      (el) => el.offsetParent !== null && !(el as HTMLButtonElement).disabled && el.tabIndex >= 0,
    );
    els.forEach((el, i) => (el.dataset.tabProbe = String(i)));
    return els.length;
  }, selector);
  expect(count).toBeGreaterThanOrEqual(3);
  const reached = new Set<string>();
  for (let i = 0; i < 100 && reached.size < count; i++) {
    await page.keyboard.press("Tab");
    const probe = await page.evaluate(() => (document.activeElement as HTMLElement | null)?.dataset.tabProbe);
    if (probe !== undefined) reached.add(probe);
  }
  return page.evaluate(
    (seen) =>
      [...document.querySelectorAll<HTMLElement>("[data-tab-probe]")]
        .filter((el) => !seen.includes(el.dataset.tabProbe!) && el.offsetParent !== null && el.tabIndex >= 0)
        .map((el) => el.dataset.testid ?? el.textContent?.trim().slice(0, 60) ?? el.tagName),
    [...reached],
  );
}

test("Tab reaches every control in presenter mode, and Enter on the focused button leaves it", async ({ page }) => {
  await openApp(page, "#present=1");
  expect(await unreachedByTab(page, "button, input, a[href], [tabindex]")).toEqual([]);
  // keyboard only: focus the presenter button and press Enter
  await page.getByTestId("present-toggle").focus();
  await page.keyboard.press("Enter");
  await expect(html(page)).not.toHaveAttribute("data-present", "");
});

test("Tab reaches every control of the normal page too", async ({ page }) => {
  await openApp(page);
  expect(await unreachedByTab(page, "button, input")).toEqual([]);
});

test("a focused handle moves with the arrow keys (Shift: larger steps; Alt+↑/↓: depth)", async ({ page }) => {
  await openApp(page);
  await page.getByTestId("handle-P").focus();
  await page.keyboard.press("ArrowRight");
  await page.keyboard.press("Shift+ArrowUp");
  await page.keyboard.press("Alt+ArrowDown");
  const P = await page.evaluate(
    () =>
      (window as unknown as { __raytri: { store: { scene: { value: { P: number[] } } } } }).__raytri.store.scene.value
        .P,
  );
  expect(P).toEqual([0.6, 1.5, 1.4]);
});

test("a presentation clicker steps the walkthrough in presenter mode: PageDown/PageUp and →/←", async ({ page }) => {
  await openApp(page, "#present=1&step=1");
  await expect(html(page)).toHaveAttribute("data-present", "");
  const counter = page.getByTestId("step-counter");
  await expect(counter).toBeVisible(); // the lecture itself is not editing chrome
  await expect(counter).toContainText("Step 1 of");
  await page.keyboard.press("PageDown");
  await page.keyboard.press("PageDown");
  await expect(counter).toContainText("Step 3 of");
  await page.keyboard.press("PageUp");
  await expect(counter).toContainText("Step 2 of");
  await page.keyboard.press("ArrowRight");
  await expect(counter).toContainText("Step 3 of");
  await page.keyboard.press("ArrowLeft");
  await expect(counter).toContainText("Step 2 of");
  await expect.poll(() => page.evaluate(() => location.hash)).toMatch(/step=2(&|$)/);
  await expect(html(page)).toHaveAttribute("data-present", "");
  await page.screenshot({ path: test.info().outputPath("present-walkthrough-1920x1080.png") });
});

for (const [width, height] of [
  [1920, 1080],
  [1280, 720],
] as const) {
  test(`presenter mode at ${width}×${height}: AAA contrast, and the step, the verdict and the inset on one screen`, async ({
    page,
  }) => {
    await page.setViewportSize({ width, height });
    await openApp(page, "#present=1&step=11");
    await settledScene(page);
    await page.waitForTimeout(400); // the stale-answer fade
    // axe computes each text's contrast from the page's own colours: 7:1 in the contrast theme.
    const { violations } = await new AxeBuilder({ page }).withRules(["color-contrast-enhanced"]).analyze();
    expect(violations.flatMap((v) => v.nodes.map((n) => `${n.target.join(" ")}: ${n.any[0]?.message}`))).toEqual([]);
    const layout = await page.evaluate(() => {
      const bottom = (selector: string) => document.querySelector(selector)!.getBoundingClientRect().bottom;
      const inset = document.querySelector('[data-panel="uv-inset"]')!;
      const svg = inset.querySelector("svg")!;
      const scale = svg.getBoundingClientRect().width / svg.viewBox.baseVal.width;
      const px = (e: Element) => parseFloat(getComputedStyle(e).fontSize);
      const sizes = [
        ...[...inset.querySelectorAll("text")].map((e) => px(e) * scale),
        ...[...inset.querySelectorAll("h2, p, span")].filter((e) => e.textContent?.trim()).map(px),
      ];
      return {
        bottoms: ['[data-testid="walkthrough"]', '[data-panel="verdict"]', '[data-panel="uv-inset"]'].map(bottom),
        smallest: Math.min(...sizes),
      };
    });
    for (const b of layout.bottoms) expect(b).toBeLessThanOrEqual(height);
    if (height === 1080) expect(layout.smallest).toBeGreaterThanOrEqual(24);
  });
}
