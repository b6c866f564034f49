// Exercise mode: predict, then check. The answer is hidden until the student commits.
import { expect, test, type Page } from "./test";
import { currentScene, openApp, pageErrors, settledScene } from "./app";

test.afterEach(({ page }) => expect(pageErrors(page)).toEqual([]));

/** Python's own answer for the scene on screen: hit, miss, or no single crossing. */
const pythonGuess = (page: Page) =>
  page.evaluate(() => {
    const r = (
      window as unknown as {
        __raytri: { store: { result: { value: { ok: true; intersect: { status: string; behind: boolean } } } } };
      }
    ).__raytri.store.result.value.intersect;
    if (r.status === "parallel" || r.status === "degenerate") return "none";
    return r.status === "inside" && !r.behind ? "hit" : "miss";
  });

test("a question hides the verdict; the answer reveals Python's verdict and the score counts", async ({ page }) => {
  await openApp(page);
  await page.getByTestId("tab-exercise").click();
  await expect(page.getByTestId("exercise-score")).toHaveAttribute("data-value", "0/0");
  await page.getByTestId("exercise-new").click();
  await settledScene(page);
  await expect(page.getByTestId("verdict")).toBeHidden();
  await expect(page.locator("#solution-panel")).toBeHidden();
  await expect(page.locator("#uv-panel")).toBeHidden();
  const right = await pythonGuess(page);
  await page.getByTestId(`guess-${right}`).click();
  const reveal = page.getByTestId("exercise-reveal");
  await expect(reveal).toBeVisible();
  await expect(reveal).toHaveAttribute("data-expected", right);
  await expect(reveal).toHaveAttribute("data-right", "true");
  await expect(page.getByTestId("exercise-score")).toHaveAttribute("data-value", "1/1");
  await expect(page.getByTestId("verdict")).toBeVisible();

  // A wrong answer counts too, and the step that explains it opens the walkthrough there.
  await page.getByTestId("exercise-new").click();
  await settledScene(page);
  const expected = await pythonGuess(page);
  const wrong = expected === "hit" ? "miss" : "hit";
  await page.getByTestId(`guess-${wrong}`).click();
  await expect(reveal).toHaveAttribute("data-right", "false");
  await expect(page.getByTestId("exercise-score")).toHaveAttribute("data-value", "1/2");
  const stepTitle = await page.getByTestId("exercise-step").textContent();
  await page.getByTestId("exercise-step").click();
  await expect(page.getByTestId("step-title")).toHaveText(stepTitle!);
});

test("opening the tab deals a hidden scene at once, and the first click answers", async ({ page }) => {
  await openApp(page);
  const before = JSON.stringify(await currentScene(page));
  await page.getByTestId("tab-exercise").click();
  await expect(page.getByTestId("verdict")).toBeHidden(); // a question is open, no click on New scene
  await expect.poll(async () => JSON.stringify(await currentScene(page))).not.toBe(before);
  // Clicked at once, maybe before Python has answered the new scene: that one click counts.
  await page.getByTestId("guess-miss").click();
  await expect(page.getByTestId("exercise-reveal")).toBeVisible();
  await expect(page.getByTestId("exercise-score")).toHaveAttribute("data-value", /^[01]\/1$/);
});

test("the harder level asks for u and v and says how close the estimate was", async ({ page }) => {
  await openApp(page);
  await page.getByTestId("tab-exercise").click();
  await page.getByTestId("exercise-harder").check();
  let uv: [number, number] | null = null;
  for (let tries = 0; tries < 20 && !uv; tries++) {
    await page.getByTestId("exercise-new").click();
    await settledScene(page);
    uv = await page.evaluate(() => {
      const r = (
        window as unknown as {
          __raytri: { store: { result: { value: { intersect: { u: number | null; v: number | null } } } } };
        }
      ).__raytri.store.result.value.intersect;
      return r.u === null || r.v === null ? null : [r.u, r.v];
    });
  }
  expect(uv).not.toBeNull();
  const [u, v] = uv!;
  await expect(page.getByTestId("guess-u")).toBeVisible();
  await page.getByTestId("guess-u").fill((u + 0.05).toFixed(3));
  await page.getByTestId("guess-v").fill((v - 0.05).toFixed(3));
  await page.getByTestId(`guess-${await pythonGuess(page)}`).click();
  await expect(page.getByTestId("exercise-reveal")).toContainText("): close.");
  await expect(page.getByTestId("exercise-reveal")).toContainText(
    "Off by 0.05 in u and 0.05 in v; within ±0.15 counts as close.",
  );
  await expect(page.getByTestId("exercise-score")).toHaveAttribute("data-value", "1/1");
});

test("a chosen set: cases=… asks those cases in turn, and the score is final after the last", async ({ page }) => {
  await openApp(page, "#cases=parallel,edge-hit&pass=50%25");
  // The set opens the exercise tab on its first question, the first case.
  await expect(page.getByTestId("exercise-set")).toHaveText("Set of 2: 0 answered so far (pass mark 50 %).");
  await expect.poll(async () => (await currentScene(page)).r).toEqual([1, 0, 0]); // parallel: r along e12
  await settledScene(page);
  expect(await pythonGuess(page)).toBe("none");
  await page.getByTestId("guess-none").click();
  await expect(page.getByTestId("exercise-reveal")).toHaveAttribute("data-right", "true");
  await page.getByTestId("exercise-new").click();
  await settledScene(page);
  expect((await currentScene(page)).P).toEqual([1, 1, 1]); // edge-hit
  const right = await pythonGuess(page);
  await page.getByTestId(`guess-${right === "hit" ? "miss" : "hit"}`).click();
  await expect(page.getByTestId("exercise-score")).toHaveAttribute("data-value", "1/2");
  await expect(page.getByTestId("exercise-set")).toHaveText("Set complete: 1 of 2 right, passed (pass mark 50 %).");
  await expect(page.getByTestId("exercise-new")).toBeDisabled();
});

test("a bad set value is named in a notice and the exercise goes on without it", async ({ page }) => {
  await openApp(page, "#questions=0&cases=distance-face");
  await expect(page.getByTestId("notices")).toContainText(
    "questions “0” is not a whole number from 1 to 100; ignored.",
  );
  await expect(page.getByTestId("notices")).toContainText(
    "cases “distance-face” is not a list of the exercise's cases",
  );
  await page.getByTestId("tab-exercise").click();
  await expect(page.getByTestId("exercise-set")).toBeHidden();
});
