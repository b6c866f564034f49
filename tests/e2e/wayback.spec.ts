// A way back and a way in: undo/redo of scene changes (a drag is one step) by keys and buttons,
// Ctrl+Z left to text boxes, Reset scene, the first visit's prompt, and the "?" overlay.
import { expect, test, type Page } from "./test";
import { currentScene, openApp, pageErrors, settledScene, value, screen } from "./app";

test.afterEach(({ page }) => expect(pageErrors(page)).toEqual([]));

type Point = { x: number; y: number };
/** What the page shows: the v2 coordinate boxes and Python's α, u, v. */
async function shown(page: Page) {
  await settledScene(page);
  const box = (axis: string) => page.getByTestId(`input-v2-${axis}`).inputValue();
  return {
    v2: [await box("x"), await box("y"), await box("z")],
    alpha: await value(page, "alpha"),
    u: await value(page, "u"),
    v: await value(page, "v"),
  };
}

test("a real drag is undone by Ctrl+Z and redone by Ctrl+Shift+Z, numbers and all", async ({ page }) => {
  await openApp(page);
  await expect(page.getByTestId("undo")).toBeDisabled();
  const before = await shown(page);
  expect(before.v2).toEqual(["2", "0", "0"]);
  const start = await screen(page, "v2");
  await page.mouse.move(start.x, start.y);
  await page.mouse.down();
  for (let i = 1; i <= 10; i++) await page.mouse.move(start.x - 6 * i, start.y - 4 * i);
  await page.mouse.up();
  await expect.poll(async () => (await currentScene(page)).v2).not.toEqual([2, 0, 0]);
  const dragged = await shown(page);
  expect(dragged.u).not.toBe(before.u);
  await expect(page.getByTestId("undo")).toBeEnabled();
  await expect(page.getByTestId("undo")).toHaveAttribute("title", /Undo dragging v2 \(Ctrl\+Z\)/);

  await page.keyboard.press("Control+z"); // one drag, one step, however many moves it had
  await expect(page.getByTestId("input-v2-x")).toHaveValue("2");
  expect(await shown(page)).toEqual(before);
  await expect(page.getByTestId("undo")).toBeDisabled();
  await expect(page.getByTestId("redo")).toBeEnabled();

  await page.keyboard.press("Control+Shift+Z");
  await expect(page.getByTestId("input-v2-x")).toHaveValue(dragged.v2[0]!);
  expect(await shown(page)).toEqual(dragged);

  // the buttons do the same
  await page.getByTestId("undo").click();
  await expect(page.getByTestId("input-v2-x")).toHaveValue("2");
  await page.getByTestId("redo").click();
  await expect(page.getByTestId("input-v2-x")).toHaveValue(dragged.v2[0]!);
});

test("Ctrl+Z in a coordinate box is the box's own undo, not the scene's", async ({ page }) => {
  await openApp(page);
  const x = page.getByTestId("input-P-x");
  await x.fill("1");
  await x.press("Enter");
  await expect.poll(async () => (await currentScene(page)).P).toEqual([1, 0.5, 1.5]);
  const y = page.getByTestId("input-P-y");
  await y.focus();
  await y.press("End");
  await page.keyboard.type("9");
  await expect(y).toHaveValue("0.59");
  await page.keyboard.press("Control+z");
  await expect(y).toHaveValue("0.5"); // the text box undid the typing
  expect((await currentScene(page)).P).toEqual([1, 0.5, 1.5]); // the scene did not move
  await expect(page.getByTestId("undo")).toBeEnabled();
  await page.getByTestId("undo").click();
  await expect.poll(async () => (await currentScene(page)).P).toEqual([0.5, 0.5, 1.5]);
});

test("Reset scene goes back to the scene the page was opened with, and can be undone", async ({ page }) => {
  await openApp(page, "#v1=0,0,0&v2=2,0,0&v3=0,2,0&P=0.2,0.3,2&r=0,0,-1");
  const opened = await currentScene(page);
  await expect(page.getByTestId("reset-scene")).toHaveAttribute("title", /opened with/);
  await expect(page.getByTestId("reset-scene")).toBeDisabled(); // nothing to reset yet
  await page.getByTestId("tab-gallery").click();
  await page.getByTestId("case-parallel").click();
  await expect.poll(async () => (await currentScene(page)).P).not.toEqual(opened.P);
  const moved = await currentScene(page);
  await page.getByTestId("reset-scene").click();
  await expect.poll(() => currentScene(page)).toEqual(opened);
  await expect(page.getByTestId("input-P-x")).toHaveValue("0.2");
  await page.locator("body").press("Control+z");
  await expect.poll(() => currentScene(page)).toEqual(moved);
});

test("the first visit offers the walkthrough once; dismissed, it stays away after a reload", async ({ page }) => {
  await openApp(page);
  const prompt = page.getByTestId("welcome");
  await expect(prompt).toBeVisible();
  await expect(prompt).toContainText("Start here");
  await page.getByTestId("welcome-dismiss").click();
  await expect(prompt).toBeHidden();
  await page.reload();
  await expect(page.getByTestId("engine")).toHaveAttribute("data-state", /loading|ready/);
  await expect(page.getByTestId("view")).toBeVisible();
  await expect(page.locator("#welcome")).toBeHidden();
});

test("the prompt's button opens the walkthrough; not shown in an embed or for a link to a step", async ({ page }) => {
  // A new hash alone does not load the page again: each link is loaded afresh.
  const load = async (hash: string) => {
    await page.goto(`./${hash}`);
    await page.reload();
    await expect(page.getByTestId("view")).toBeVisible();
    await expect(page.getByTestId("help-open")).toBeAttached(); // the last chunk is mounted
  };
  for (const hash of ["#embed=1", "#step=3", "#preset=edge-hit", "#mode=distance"]) {
    await load(hash);
    await expect(page.locator("#welcome"), hash).toBeHidden();
  }
  await load("#v1=0,0,0");
  await page.getByTestId("welcome-start").click();
  await expect(page.getByTestId("step-counter")).toContainText("Step 1");
  await expect(page.getByTestId("welcome")).toBeHidden();
});

test('"?" opens the gestures and keys, read from the page\'s shortcuts; Esc closes it', async ({ page }) => {
  await openApp(page);
  await expect(page.getByTestId("help-open")).toBeVisible();
  const help = page.getByTestId("help");
  await expect(help).toBeHidden();
  await page.locator("body").press("?");
  await expect(help).toBeVisible();
  const keys = page.getByTestId("help-keys");
  for (const text of ["Ctrl+Z", "Undo", "Ctrl+Shift+Z", "Redo", "→ / Page Down", "Esc", "Presenter mode", "X / Y / Z"])
    await expect(keys).toContainText(text);
  await expect(page.getByTestId("help-gestures")).toContainText("Shift+drag");
  await expect(page.getByTestId("help-handle-keys")).toContainText("Alt+↑");
  await page.screenshot({ path: test.info().outputPath("help-1280x800.png") });
  await page.keyboard.press("Escape");
  await expect(help).toBeHidden();
  await page.getByTestId("help-open").click();
  await expect(help).toBeVisible();
  await page.keyboard.press("?");
  await expect(help).toBeHidden();
});
