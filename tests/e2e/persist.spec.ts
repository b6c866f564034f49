// Nothing a student did is lost: Python edits are saved as they are typed and come back after a
// reload; Reset asks first and keeps the discarded edits for one undo; the exercise score
// survives a reload. Storage that is refused or holds junk never breaks the page.
import { expect, test, type Page } from "./test";
import { readFileSync } from "node:fs";
import { openApp, pageErrors, settledScene } from "./app";

test.afterEach(({ page }) => expect(pageErrors(page)).toEqual([]));

const MARK = "# my edit: P + alpha r";
const shown = (page: Page) =>
  page.evaluate(() =>
    (window as unknown as { __raytri: { python: { files(): Record<string, string> } } }).__raytri.python.files(),
  );

async function openPython(page: Page): Promise<void> {
  await page.getByTestId("tab-python").click();
  await expect(page.getByTestId("python-status")).toHaveAttribute("data-state", "shipped");
}

/** Types at the end of intersect.py, key by key, as a student does. */
async function typeEdit(page: Page): Promise<void> {
  await page.locator('.py-files [data-file="intersect.py"]').click();
  await page.locator(".cm-content").click();
  await page.keyboard.press("Control+End");
  await page.keyboard.press("Enter");
  await page.keyboard.type(MARK);
}

test("edits are saved as they are typed and come back after a reload", async ({ page }) => {
  await openApp(page);
  await openPython(page);
  await typeEdit(page);
  // Saved without any Run or blur: a crash right now would lose nothing.
  const saved = await page.evaluate(() => localStorage.getItem("raytri:python:intersect.py"));
  expect(saved).toContain(MARK);
  await page.reload();
  await expect(page.getByTestId("engine")).toHaveAttribute("data-state", "ready", { timeout: 60_000 });
  await openPython(page);
  await expect(page.getByTestId("python-status")).toContainText("saved edits to intersect.py are back");
  const files = await shown(page);
  expect(files["intersect.py"]).toBe(readFileSync("py/raytri/intersect.py", "utf-8") + "\n" + MARK);
  expect(files["web.py"]).toBe(readFileSync("py/raytri/web.py", "utf-8"));
});

test("Reset asks before discarding edits, and Undo brings them back", async ({ page }) => {
  await openApp(page);
  await settledScene(page);
  await openPython(page);
  await typeEdit(page);
  await page.getByTestId("python-reset").click();
  const ask = page.getByTestId("python-ask");
  await expect(ask).toContainText("Discard your edits to intersect.py");
  await page.getByTestId("python-reset-cancel").click();
  await expect(ask).toBeHidden();
  expect((await shown(page))["intersect.py"]).toContain(MARK);

  await page.getByTestId("python-reset").click();
  await page.getByTestId("python-reset-confirm").click();
  await expect(page.getByTestId("python-status")).toHaveAttribute("data-state", "shipped");
  expect((await shown(page))["intersect.py"]).not.toContain(MARK);
  expect(await page.evaluate(() => localStorage.getItem("raytri:python:intersect.py"))).toBeNull();
  // The undo survives a reload too (one undo: Dismiss forgets it).
  await page.reload();
  await expect(page.getByTestId("engine")).toHaveAttribute("data-state", "ready", { timeout: 60_000 });
  await openPython(page);
  expect((await shown(page))["intersect.py"]).not.toContain(MARK);
  await page.getByTestId("python-undo").click();
  expect((await shown(page))["intersect.py"]).toContain(MARK);
  await expect(page.getByTestId("python-undo")).toHaveCount(0);
});

test("Undo right after Reset restores the discarded edits and saves them again", async ({ page }) => {
  await openApp(page);
  await openPython(page);
  await typeEdit(page);
  await page.getByTestId("python-reset").click();
  await page.getByTestId("python-reset-confirm").click();
  await expect(page.getByTestId("python-status")).toHaveAttribute("data-state", "shipped");
  await page.getByTestId("python-undo").click();
  expect((await shown(page))["intersect.py"]).toContain(MARK);
  expect(await page.evaluate(() => localStorage.getItem("raytri:python:intersect.py"))).toContain(MARK);
  // Reset without edits asks nothing.
  await page.getByTestId("python-reset").click();
  await page.getByTestId("python-reset-confirm").click();
  await page.getByTestId("python-undo-close").click();
  await page.getByTestId("python-reset").click();
  await expect(page.getByTestId("python-ask")).toBeHidden();
});

test("the exercise score survives a reload", async ({ page }) => {
  await openApp(page);
  await page.getByTestId("tab-exercise").click();
  await page.getByTestId("exercise-new").click();
  await settledScene(page);
  await page.getByTestId("guess-hit").click();
  const score = await page.getByTestId("exercise-score").getAttribute("data-value");
  expect(score).toMatch(/^[01]\/1$/);
  await page.reload();
  await expect(page.getByTestId("engine")).toHaveAttribute("data-state", "ready", { timeout: 60_000 });
  await page.getByTestId("tab-exercise").click();
  await expect(page.getByTestId("exercise-score")).toHaveAttribute("data-value", score!);
});

test("hostile stored values are ignored", async ({ page }) => {
  await page.addInitScript(() => {
    if (sessionStorage.getItem("seeded")) return;
    sessionStorage.setItem("seeded", "1");
    sessionStorage.setItem("raytri:exercise-score", '{"right": 9, "asked": 2}');
    localStorage.setItem("raytri:python-undo", '{"__proto__": {"x": 1}, "intersect.py": 42}');
    localStorage.setItem("raytri:python:../../etc.py", "<img src=x onerror=alert(1)>");
  });
  await openApp(page);
  await page.getByTestId("tab-exercise").click();
  await expect(page.getByTestId("exercise-score")).toHaveAttribute("data-value", "0/0");
  await openPython(page);
  await expect(page.getByTestId("python-status")).toHaveText("Running the shipped solver.");
  expect((await shown(page))["intersect.py"]).toBe(readFileSync("py/raytri/intersect.py", "utf-8"));
});

test("where storage is refused the page keeps working (nothing is kept)", async ({ page }) => {
  await page.addInitScript(() => {
    for (const name of ["localStorage", "sessionStorage"])
      Object.defineProperty(window, name, {
        get() {
          throw new DOMException("The document is sandboxed", "SecurityError");
        },
      });
  });
  await openApp(page);
  await openPython(page);
  await typeEdit(page);
  expect((await shown(page))["intersect.py"]).toContain(MARK);
  await page.getByTestId("python-reset").click();
  await page.getByTestId("python-reset-confirm").click();
  await expect(page.getByTestId("python-status")).toHaveAttribute("data-state", "shipped");
  await page.getByTestId("tab-exercise").click();
  await page.getByTestId("exercise-new").click();
  await settledScene(page);
  await page.getByTestId("guess-miss").click();
  await expect(page.getByTestId("exercise-score")).toHaveAttribute("data-value", /^[01]\/1$/);
});
