// Start-up from the memory snapshot (scripts/make-snapshot.mjs, public/pyodide/snapshot.bin),
// and the normal start when that file is missing, damaged or made by another runtime build.
import { expect, test, type Page } from "./test";
import { expectPythonMatches, openApp, pageErrors, settledScene } from "./app";

test.afterEach(({ page }) => expect(pageErrors(page)).toEqual([]));

const SNAPSHOT = "**/pyodide/snapshot.bin";
const engineState = (page: Page) =>
  page.evaluate(
    () =>
      (window as unknown as { __raytri: { store: { engine: { value: { fromSnapshot?: boolean } } } } }).__raytri.store
        .engine.value,
  );

test("Python starts from the snapshot, and answers as Python does", async ({ page }) => {
  await openApp(page);
  expect((await engineState(page)).fromSnapshot).toBe(true);
  await expect(page.getByTestId("engine")).toHaveAttribute("title", /started from a memory snapshot/);
  await settledScene(page);
  await page.getByTestId("input-P-x").fill("0.8");
  await page.getByTestId("input-P-x").press("Enter");
  await settledScene(page);
  await expectPythonMatches(page);
});

for (const [what, body] of [
  ["missing", null],
  ["damaged", () => Buffer.alloc(64 * 1024, 7)],
  [
    "made by another runtime build",
    async (page: Page) => {
      // A real snapshot with its build id (bytes 16–47 of the header) changed.
      const bytes = Buffer.from(await (await page.request.get("./pyodide/snapshot.bin")).body());
      for (let i = 16; i < 48; i++) bytes[i] = bytes[i]! ^ 0xff;
      return bytes;
    },
  ],
] as const) {
  test(`a snapshot that is ${what}: Python starts the normal way and answers`, async ({ page }) => {
    const warnings: string[] = [];
    page.on("console", (m) => m.type() === "warning" && warnings.push(m.text()));
    const replacement = body ? await body(page) : null;
    await page.route(SNAPSHOT, (route) =>
      replacement ? route.fulfill({ status: 200, body: replacement }) : route.fulfill({ status: 404, body: "" }),
    );
    await openApp(page);
    expect((await engineState(page)).fromSnapshot).toBe(false);
    await expect(page.getByTestId("engine")).not.toHaveAttribute("title", /snapshot/);
    if (replacement) expect(warnings.join("\n")).toMatch(/snapshot did not restore/);
    await settledScene(page);
    await expectPythonMatches(page);
  });
}

test("numpy's wheel downloads while the runtime does: no fetch waits for Python to start", async ({ page }) => {
  let wheelAsked = false;
  let wheelAskedWhileWasmHeld = false;
  page.on("request", (r) => {
    if (/numpy-.*\.whl$/.test(r.url())) wheelAsked = true;
  });
  // Hold the runtime's wasm back: Python cannot start until it arrives.
  await page.route("**/pyodide/pyodide.asm.wasm", async (route) => {
    for (let i = 0; i < 100 && !wheelAsked; i++) await new Promise((r) => setTimeout(r, 50));
    wheelAskedWhileWasmHeld = wheelAsked;
    await route.continue();
  });
  await openApp(page);
  expect(wheelAskedWhileWasmHeld).toBe(true);
  await settledScene(page);
  await expectPythonMatches(page);
});
