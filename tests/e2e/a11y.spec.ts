// axe-core in every mode: no serious or critical violations (WCAG 2.1 A/AA rules), once Python's
// answer is on screen. Also: the verdict and α, u, v are announced politely when they change.
import AxeBuilder from "@axe-core/playwright";
import { expect, test, type Page } from "./test";
import { openApp, pageErrors, settledScene } from "./app";

test.afterEach(({ page }) => expect(pageErrors(page)).toEqual([]));

async function expectNoSeriousViolations(page: Page): Promise<void> {
  const results = await new AxeBuilder({ page }).withTags(["wcag2a", "wcag2aa", "wcag21a", "wcag21aa"]).analyze();
  const serious = results.violations
    .filter((v) => v.impact === "serious" || v.impact === "critical")
    .map((v) => `${v.id}: ${v.help} — ${v.nodes.map((n) => n.target.join(" ")).join(", ")}`);
  expect(serious).toEqual([]);
}

const MODES: [string, string, "light" | "dark"][] = [
  ["light", "#theme=light", "light"],
  ["dark", "#theme=dark", "dark"],
  ["system dark", "", "dark"],
  ["presenter", "#present=1", "light"],
  ["embed", "#embed=1", "light"],
  ["embed, every panel, dark", "#embed=1&panels=verdict,solution,equation,coordinates&theme=dark", "dark"],
  ["outside, behind P", "#P=3,3,-1&r=0.1,0.1,-1&theme=dark", "dark"],
];

for (const [name, hash, scheme] of MODES) {
  test(`axe: no serious or critical violations (${name})`, async ({ page }) => {
    await page.emulateMedia({ colorScheme: scheme });
    await openApp(page, hash);
    await settledScene(page);
    await page.waitForTimeout(400); // let the stale-answer fade finish
    await expectNoSeriousViolations(page);
  });
}

test("the verdict and α, u, v are announced politely when they change", async ({ page }) => {
  await openApp(page);
  await settledScene(page);
  const live = page.locator('[data-testid="verdict"] ~ [aria-live="polite"]');
  await expect(live).toHaveText(/Inside the triangle.*α = 1\.5, u = 0\.325, v = 0\.325/);
  await page.getByTestId("handle-P").focus();
  await page.keyboard.press("Shift+ArrowRight");
  await page.keyboard.press("Shift+ArrowRight"); // P = (2.5, 0.5, 1.5): outside
  await expect(live).toHaveText(/Outside the triangle.*α = 1\.5, u = 1\.32, v = 0\.325/);
});

test("colour is not the only cue: every quantity in the view has a text label", async ({ page }) => {
  await openApp(page);
  await settledScene(page);
  const labels = await page
    .locator("[data-label]")
    .evaluateAll((els) => els.map((e) => (e as HTMLElement).dataset.label));
  for (const name of ["v1", "v2", "v3", "P", "r", "n", "e12", "e13", "p"]) expect(labels).toContain(name);
});
