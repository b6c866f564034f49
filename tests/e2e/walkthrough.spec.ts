// The guided walkthrough: keys and buttons step through the lecture, the hash follows, the
// equations carry Python's live numbers.
import { expect, test, type Page } from "./test";
import { openApp, pageErrors, settledScene, value } from "./app";

test.afterEach(({ page }) => expect(pageErrors(page)).toEqual([]));

const hashStep = (page: Page) => page.evaluate(() => /(?:^#|&)step=(\d+)/.exec(location.hash)?.[1] ?? null);

test("→/← and PageDown/PageUp step the walkthrough and the hash follows", async ({ page }) => {
  await openApp(page);
  await page.getByTestId("tab-walkthrough").click();
  const counter = page.getByTestId("step-counter");
  await expect(counter).toHaveText("Step 1 of 13");
  await expect(page.getByTestId("step-title")).toHaveText("Basics of a triangle");
  await page.keyboard.press("ArrowRight");
  await expect(page.getByTestId("step-title")).toHaveText("Edge vectors and the normal");
  await expect.poll(() => hashStep(page)).toBe("2");
  await page.keyboard.press("PageDown");
  await page.keyboard.press("PageDown");
  await expect(counter).toHaveText("Step 4 of 13");
  await expect.poll(() => hashStep(page)).toBe("4");
  await page.keyboard.press("PageUp");
  await expect(counter).toHaveText("Step 3 of 13");
  await page.keyboard.press("ArrowLeft");
  await expect(page.getByTestId("step-title")).toHaveText("Edge vectors and the normal");
  await expect.poll(() => hashStep(page)).toBe("2");
  // The buttons do the same.
  await page.getByTestId("step-next").click();
  await expect(page.getByTestId("step-title")).toHaveText("Barycentric coordinates (u, v)");
  // The view emphasises what the step speaks about.
  await expect(page.getByTestId("view")).toHaveAttribute("data-focus", "e12 e13 p");
});

test("a link to step=N opens that step; the last steps switch to distance mode", async ({ page }) => {
  await openApp(page, "#step=10");
  await expect(page.getByTestId("step-title")).toHaveText("The inside test");
  await page.keyboard.press("ArrowRight");
  await expect(page.getByTestId("step-title")).toHaveText("Distance to the triangle, step 1");
  await expect.poll(() => page.evaluate(() => location.hash.includes("mode=distance"))).toBe(true);
  await page.keyboard.press("ArrowLeft");
  await expect.poll(() => page.evaluate(() => location.hash.includes("mode=distance"))).toBe(false);
});

test("the link's step number is the one the page shows (step=3 is Step 3 of 13)", async ({ page }) => {
  await openApp(page, "#step=3");
  await expect(page.getByTestId("step-counter")).toHaveText("Step 3 of 13");
  await expect(page.getByTestId("step-title")).toHaveText("Barycentric coordinates (u, v)");
  await page.keyboard.press("ArrowRight");
  await expect.poll(() => hashStep(page)).toBe("4");
});

test("swapping v2 and v3 on the normal step flips n", async ({ page }) => {
  await openApp(page, "#step=2");
  await settledScene(page);
  const tex = page.getByTestId("step-tex");
  await expect(tex).toContainText("(0,0,4)".replace(/,/g, ", "));
  await page.getByTestId("swap-vertices").click();
  await settledScene(page);
  await expect(tex).toContainText("(0, 0, −4)");
});

test("on the inside-test step, changing the scene updates u, v and u + v against their bounds", async ({ page }) => {
  await openApp(page, "#step=10");
  await settledScene(page);
  const tex = page.getByTestId("step-tex");
  await expect(tex).toContainText("u=0.325");
  // Move P with the keyboard (coordinates table), as a student would while on this step.
  const input = page.getByLabel("P x");
  await input.fill("2.5");
  await input.press("Enter");
  await settledScene(page);
  const u = (await value(page, "u")) as number;
  expect(u).toBeGreaterThan(1);
  await expect(tex).toContainText(`u=${String(u).slice(0, 4)}`);
  await expect(page.getByTestId("verdict")).toHaveAttribute("data-value", "outside");
});
