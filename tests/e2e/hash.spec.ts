// The URL hash: bad links fall back to defaults with a notice; the page follows hash changes.
import { expect, test } from "./test";
import { hashOf, numbers, openApp, pageErrors, settledScene } from "./app";

test.afterEach(({ page }) => expect(pageErrors(page)).toEqual([]));

const DEFAULT_P = [0.5, 0.5, 1.5];

test("a malformed hash shows a notice and uses the defaults, and the page still solves", async ({ page }) => {
  await openApp(page, "#v1=1,2&P=NaN,0,0&r=<img src=x onerror=alert(1)>,0,0");
  const notices = page.getByTestId("notices");
  await expect(notices).toBeVisible();
  await expect(notices).toContainText("v1 needs 3 numbers");
  await expect(notices).toContainText("P “NaN” is not a finite number");
  await expect(notices).toContainText("<img src=x onerror=alert(1)>"); // shown as text
  expect(await page.locator("#notices img").count()).toBe(0); // never as markup
  const scene = await settledScene(page);
  expect(scene.P).toEqual(DEFAULT_P);
  await expect(page.getByTestId("verdict")).toHaveAttribute("data-value", "inside");
  await notices.getByRole("button", { name: "Dismiss" }).click();
  await expect(notices).toBeHidden();
});

test("the page follows a pasted link and back/forward", async ({ page }) => {
  await openApp(page, hashOf({ P: [0.5, 0.5, 1] }));
  await settledScene(page);
  expect((await numbers(page)).alpha).toBeCloseTo(1, 12);
  await page.evaluate(() => (location.hash = "#P=0.5,0.5,3&r=0,0,-1"));
  await expect.poll(async () => (await numbers(page)).alpha).toBe(3);
  await page.goBack();
  await expect.poll(async () => (await settledScene(page)).P).toEqual([0.5, 0.5, 1]);
});

test("moving a handle writes the scene back into the hash, so the link reproduces it", async ({ page }) => {
  await openApp(page);
  await page.getByTestId("input-P-z").fill("2.5e-1");
  await page.getByTestId("input-P-z").press("Enter");
  await expect.poll(() => page.evaluate(() => location.hash)).toContain("P=0.5,0.5,0.25");
  const link = await page.evaluate(() => location.href);
  const { alpha } = await numbers(page);
  const other = await page.context().newPage();
  await openApp(other, new URL(link).hash);
  await settledScene(other);
  expect((await numbers(other)).alpha).toBe(alpha);
});
