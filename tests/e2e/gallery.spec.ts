// The cases gallery: every named scene opens with one click (and as a permalink) and shows its verdict.
import { expect, test } from "./test";
import cases from "../../web/src/cases/cases.json" with { type: "json" };
import { openApp, pageErrors, settledScene } from "./app";

test.afterEach(({ page }) => expect(pageErrors(page)).toEqual([]));

test("every gallery case opens with one click and shows the verdict or region its caption claims", async ({ page }) => {
  await openApp(page);
  await page.getByTestId("tab-gallery").click();
  for (const c of cases) {
    await page.getByTestId(`case-${c.name}`).click();
    const scene = await settledScene(page);
    expect(scene).toEqual(c.scene);
    await expect(page.getByTestId("case-caption")).toHaveAttribute("data-case", c.name);
    await expect(page.getByTestId("case-caption")).toContainText(c.title);
    const e = c.expect as { status?: string; boundary?: string | null; behind?: boolean; region?: string };
    if (e.status) {
      const verdict = page.getByTestId("verdict");
      await expect(verdict).toBeVisible();
      await expect(verdict).toHaveAttribute("data-value", e.status);
      await expect(verdict).toHaveAttribute("data-boundary", e.boundary ?? "");
      await expect(verdict).toHaveAttribute("data-behind", String(e.behind));
    }
    if (e.region) await expect(page.getByTestId("region")).toHaveAttribute("data-value", e.region);
    await expect.poll(() => page.evaluate(() => location.hash)).toContain(`preset=${c.name}`);
  }
});

test("a case's link is a permalink: opened cold it shows the same scene and caption", async ({ page }) => {
  await openApp(page);
  await page.getByTestId("tab-gallery").click();
  const href = await page.getByTestId("case-nearly-parallel").getAttribute("href");
  expect(href).toContain("preset=nearly-parallel");
  await openApp(page, href!);
  await expect(page.getByTestId("case-caption")).toHaveAttribute("data-case", "nearly-parallel");
  await settledScene(page);
  await expect(page.getByTestId("verdict")).toHaveAttribute("data-value", "outside");
  // The nearly parallel ray: the equation panel shows the huge condition number.
  await expect(page.getByTestId("equation-panel").or(page.locator("#equation-panel"))).toContainText("condition");
});
