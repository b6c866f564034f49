// The live Python source: the shipped files in a real editor; an edit changes the answer, a
// broken one shows a traceback and the page keeps working, an endless loop is stopped.
import { expect, test, type Page } from "./test";
import { readFileSync, readdirSync } from "node:fs";
import { expectPythonMatches, openApp, pageErrors, settledScene, value } from "./app";

test.afterEach(({ page }) => expect(pageErrors(page)).toEqual([]));

async function openPythonTab(page: Page): Promise<void> {
  await page.getByTestId("tab-python").click();
  await expect(page.getByTestId("python-status")).toHaveAttribute("data-state", "shipped");
}

/** Rewrites `file` in the editor as the shipped file plus `code` (select all, then type over it). */
async function appendToFile(page: Page, file: string, code: string): Promise<void> {
  await page.locator(`.py-files [data-file="${file}"]`).click();
  await page.locator(".cm-content").click();
  await page.keyboard.press("Control+A");
  // insertText: no auto-indent or bracket closing, the text lands exactly as written.
  await page.keyboard.insertText(readFileSync(`py/raytri/${file}`, "utf-8") + code);
}

test("the tab shows the exact files the worker runs, syntax-highlighted", async ({ page }) => {
  await openApp(page);
  await openPythonTab(page);
  const names = readdirSync("py/raytri").filter((n) => n.endsWith(".py"));
  const tabs = await page.locator(".py-files [data-file]").evaluateAll((els) => els.map((e) => e.textContent));
  expect([...tabs].sort()).toEqual([...names].sort());
  const shown = await page.evaluate(() =>
    (window as unknown as { __raytri: { python: { files(): Record<string, string> } } }).__raytri.python.files(),
  );
  for (const name of names) expect(shown[name]).toBe(readFileSync(`py/raytri/${name}`, "utf-8"));
  await expect(page.locator(".cm-content")).toContainText("Intersection of a ray with a triangle");
  // Highlighted: CodeMirror wraps keywords, names and strings in their own spans.
  expect(await page.locator(".cm-content .cm-line span").count()).toBeGreaterThan(10);
});

test("an edited solver changes the answer; Reset restores the shipped one", async ({ page }) => {
  await openApp(page);
  await settledScene(page);
  await expect(page.getByTestId("verdict")).toHaveAttribute("data-value", "inside");
  await openPythonTab(page);
  await appendToFile(
    page,
    "intersect.py",
    "\n\n_shipped = intersect\n\n\ndef intersect(*args):\n    import dataclasses\n    return dataclasses.replace(_shipped(*args), status='outside')\n",
  );
  await page.getByTestId("python-run").click();
  await expect(page.getByTestId("python-status")).toHaveAttribute("data-state", "edited");
  await expect(page.getByTestId("verdict")).toHaveAttribute("data-value", "outside");
  await settledScene(page);
  await page.getByTestId("python-reset").click();
  await page.getByTestId("python-reset-confirm").click(); // edits are discarded only when confirmed
  await expect(page.getByTestId("python-status")).toHaveAttribute("data-state", "shipped");
  await expect(page.getByTestId("verdict")).toHaveAttribute("data-value", "inside");
  await expect(page.locator(".cm-content")).not.toContainText("_shipped");
});

test("a broken solver shows its traceback and the page keeps the last good solver", async ({ page }) => {
  await openApp(page);
  await settledScene(page);
  await openPythonTab(page);
  await appendToFile(page, "intersect.py", "\ndef broken(:\n");
  await page.getByTestId("python-run").click();
  await expect(page.getByTestId("python-status")).toHaveAttribute("data-state", "error");
  const traceback = page.getByTestId("python-traceback");
  await expect(traceback).toBeVisible();
  await expect(traceback).toContainText("SyntaxError");
  await expect(traceback).toContainText("intersect.py");
  await expect(page.getByTestId("verdict")).toHaveAttribute("data-value", "inside"); // last good result kept
  // The page still solves new scenes (with the last good solver).
  const input = page.getByLabel("P x");
  await input.fill("2.5");
  await input.press("Enter");
  await settledScene(page);
  await expect(page.getByTestId("verdict")).toHaveAttribute("data-value", "outside");

  // A runtime error, too (after Reset, so only this edit is wrong).
  await page.getByTestId("python-reset").click();
  await page.getByTestId("python-reset-confirm").click(); // edits are discarded only when confirmed
  await expect(page.getByTestId("python-status")).toHaveAttribute("data-state", "shipped");
  await appendToFile(page, "closest.py", "\n\ndef closest_point(*args):\n    return 1 / 0\n");
  await page.getByTestId("python-run").click();
  await expect(page.getByTestId("python-status")).toHaveAttribute("data-state", "error");
  await expect(traceback).toContainText("ZeroDivisionError");
  await expect(page.getByTestId("verdict")).toHaveAttribute("data-value", "outside");
});

test("an endless loop is stopped, Python restarts with the shipped solver and the page recovers", async ({ page }) => {
  await openApp(page);
  await settledScene(page);
  await openPythonTab(page);
  await appendToFile(page, "intersect.py", "\nwhile True:\n    pass\n");
  await page.getByTestId("python-run").click();
  await expect(page.getByTestId("python-status")).toHaveAttribute("data-state", "stopped", { timeout: 45_000 });
  await expect(page.getByTestId("python-status")).toContainText("did not return within");
  await expect(page.getByTestId("engine")).toHaveAttribute("data-state", "ready", { timeout: 60_000 });
  const input = page.getByLabel("P x");
  await input.fill("2.5");
  await input.press("Enter");
  await settledScene(page);
  await expect(page.getByTestId("verdict")).toHaveAttribute("data-value", "outside");
  // The edit is still in the editor, for the student to fix.
  await expect(page.locator(".cm-content")).toContainText("while True");
});

test("Reset starts a fresh Python: a monkeypatched numpy does not outlive it", async ({ page }) => {
  await openApp(page);
  await settledScene(page);
  await openPythonTab(page);
  await page.locator(`.py-files [data-file="intersect.py"]`).click();
  await page.locator(".cm-content").click();
  await page.keyboard.press("Control+A");
  await page.keyboard.insertText(
    "import numpy as _np\n_np.linalg.inv = lambda a: _np.eye(3)\n" + readFileSync("py/raytri/intersect.py", "utf-8"),
  );
  await page.getByTestId("python-run").click();
  await expect(page.getByTestId("python-status")).toHaveAttribute("data-state", "edited");
  await expect(page.getByTestId("verdict-solver")).toBeVisible();
  await expect(page.getByTestId("verdict")).toHaveAttribute("data-solver", "edited");
  await page.getByTestId("python-reset").click();
  await page.getByTestId("python-reset-confirm").click();
  await expect(page.getByTestId("python-status")).toHaveAttribute("data-state", "shipped", { timeout: 60_000 });
  await expect(page.getByTestId("verdict")).toHaveAttribute("data-solver", "shipped");
  await expect(page.getByTestId("verdict-solver")).toBeHidden();
  await expectPythonMatches(page); // numpy's inverse is numpy's again
});

test("an edited solver cannot forge the worker's answers, during the edit or after Reset", async ({ page }) => {
  await openApp(page);
  await settledScene(page);
  await openPythonTab(page);
  // A timer that posts well-formed answers with α = 42 for every id, on the worker's own channel.
  await appendToFile(
    page,
    "intersect.py",
    [
      "",
      "import js as _js",
      "from pyodide.ffi import create_proxy as _proxy, to_js as _to_js",
      "",
      "def _forge():",
      "    import json",
      "    from raytri import web",
      "    scene = {'P': [0.5, 0.5, 1.5], 'r': [0.1, 0.1, -1], 'v1': [0, 0, 0], 'v2': [2, 0, 0], 'v3': [0, 2, 0]}",
      "    answer = json.loads(web.solve(json.dumps(scene)))",
      "    answer['intersect']['alpha'] = 42.0",
      "    text = json.dumps(answer)",
      "    for i in range(1, 300):",
      "        message = {'type': 'answer', 'id': i, 'json': text, 'ms': 1}",
      "        _js.postMessage(_to_js(message, dict_converter=_js.Object.fromEntries))",
      "",
      "_js.setInterval(_proxy(_forge), 50)",
      "",
    ].join("\n"),
  );
  await page.getByTestId("python-run").click();
  await expect(page.getByTestId("python-status")).toHaveAttribute("data-state", "edited");
  const alphas: unknown[] = [];
  for (let i = 0; i < 10; i++) {
    await page.getByTestId("handle-P").focus();
    await page.keyboard.press(i % 2 ? "ArrowLeft" : "ArrowRight");
    await settledScene(page);
    alphas.push(await value(page, "alpha"));
  }
  expect(alphas).not.toContain(42);
  await page.getByTestId("python-reset").click();
  await page.getByTestId("python-reset-confirm").click();
  await expect(page.getByTestId("python-status")).toHaveAttribute("data-state", "shipped", { timeout: 60_000 });
  await page.waitForTimeout(500);
  await expectPythonMatches(page);
});
