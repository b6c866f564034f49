// Faults: the worker dies (terminated from the test), Pyodide or numpy fails to load, and a
// storm of pointer events. The page must recover by itself and never show a stale answer.
import { expect, test, type Page } from "./test";
import { currentScene, expectPythonMatches, openApp, pageErrors, settledScene, type Scene, screen } from "./app";

test.afterEach(({ page }) => expect(pageErrors(page)).toEqual([]));

type Raytri = {
  __raytri: {
    store: { scene: { value: Scene }; result: { value: { scene: Scene } | null } };
    solver: { killWorkerForTest(): void };
    view: { screenPosition(n: string): { x: number; y: number } };
  };
};

const kill = (page: Page) => page.evaluate(() => (window as unknown as Raytri).__raytri.solver.killWorkerForTest());

/** What the page claims right now: is the shown answer current, and for which scene. */
const claim = (page: Page) =>
  page.evaluate(() => {
    const verdict = document.querySelector<HTMLElement>('[data-testid="verdict"]')!;
    return {
      current: verdict.dataset.current === "true",
      answered: JSON.parse(verdict.dataset.scene ?? "null") as Scene | null,
      scene: (window as unknown as Raytri).__raytri.store.scene.value,
      engine: document.querySelector<HTMLElement>('[data-testid="engine"]')!.dataset.state,
    };
  });

test("the worker killed mid-drag is restarted, and no stale answer is shown as current", async ({ page }) => {
  test.setTimeout(240_000);
  await openApp(page);
  await settledScene(page);
  const start = await screen(page, "v2");
  await page.mouse.move(start.x, start.y);
  await page.mouse.down();
  const states: string[] = [];
  // Keep dragging through the outage and the restart, until Python is back (or 400 moves).
  for (let i = 1; i <= 400; i++) {
    if (i === 10) await kill(page);
    await page.mouse.move(start.x + (i % 100), start.y - (i % 100) / 3);
    await page.waitForTimeout(30);
    const now = await claim(page);
    states.push(now.engine ?? "");
    if (now.current) expect(now.answered).toEqual(now.scene);
    if (i > 10 && states.includes("loading") && now.engine === "ready") break;
  }
  await page.mouse.move(start.x + 40, start.y - 20);
  await page.mouse.up();
  expect(states).toContain("loading"); // the page noticed the dead worker
  await expect(page.getByTestId("engine")).toHaveAttribute("data-state", "ready", { timeout: 60_000 });
  await expectPythonMatches(page); // the answer shown is Python's, for the last scene
  expect((await currentScene(page)).v2).not.toEqual([2, 0, 0]);
});

test("a worker killed while idle is noticed without any input, and comes back", async ({ page }) => {
  await openApp(page);
  await settledScene(page);
  await kill(page);
  await expect(page.getByTestId("engine")).toHaveAttribute("data-state", "loading", { timeout: 10_000 });
  await expect(page.getByTestId("engine")).toHaveAttribute("data-state", "ready", { timeout: 60_000 });
  await page.getByTestId("input-P-x").fill("0.7");
  await page.getByTestId("input-P-x").press("Enter");
  expect((await settledScene(page)).P[0]).toBe(0.7);
  await expectPythonMatches(page);
});

for (const [what, pattern, broken] of [
  ["the runtime's wasm is missing", "**/pyodide/pyodide.asm.wasm", "missing"],
  ["the numpy wheel is corrupt", "**/pyodide/numpy-*.whl", "corrupt"],
] as const) {
  test(`${what}: a clear error with Retry, the scene stays usable, Retry then succeeds`, async ({ page }) => {
    const errors: string[] = [];
    page.on("pageerror", (err) => errors.push(String(err)));
    await page.route(pattern, (route) =>
      broken === "missing"
        ? route.fulfill({ status: 404, body: "not found" })
        : route.fulfill({ status: 200, body: Buffer.from("this is not a wheel".repeat(100)) }),
    );
    // The numpy snapshot needs no wheel: refuse it, so Python starts the way that reads the wheel.
    const snapshot = "**/pyodide/numpy-snapshot.json";
    if (broken === "corrupt") await page.route(snapshot, (route) => route.fulfill({ status: 404, body: "" }));
    await page.goto("./");
    const engine = page.getByTestId("engine");
    await expect(engine).toHaveAttribute("data-state", "error", { timeout: 60_000 });
    await expect(engine).toContainText(/failed to load|could not|Python/i);
    const retry = engine.getByRole("button", { name: "Retry" });
    await expect(retry).toBeVisible();

    // The scene is still draggable and typed coordinates still apply while Python is down.
    const before = (await currentScene(page)).v3;
    const start = await screen(page, "v3");
    await page.mouse.move(start.x, start.y);
    await page.mouse.down();
    for (let i = 1; i <= 10; i++) await page.mouse.move(start.x - 4 * i, start.y + 2 * i);
    await page.mouse.up();
    expect((await currentScene(page)).v3).not.toEqual(before);

    await page.unroute(pattern);
    if (broken === "corrupt") await page.unroute(snapshot);
    await retry.click();
    await expect(engine).toHaveAttribute("data-state", "ready", { timeout: 60_000 });
    await expectPythonMatches(page);
    expect(errors).toEqual([]);
  });
}

test("a storm of 10,000 pointer moves in one second: memory stays flat, the last scene wins", async ({ page }) => {
  await openApp(page);
  await settledScene(page);
  const cdp = await page.context().newCDPSession(page);
  const heap = async () => {
    await cdp.send("HeapProfiler.collectGarbage");
    return (await cdp.send("Runtime.getHeapUsage")).usedSize;
  };
  const start = await screen(page, "P");
  await page.mouse.move(start.x, start.y);
  await page.mouse.down(); // a real press starts the drag; the storm continues it
  await page.mouse.move(start.x + 1, start.y);
  const storm = (events: number) =>
    page.evaluate(
      ({ x, y, events }) =>
        new Promise<number>((resolve) => {
          const root = document.querySelector<HTMLElement>('[data-testid="view"]')!;
          const t0 = performance.now();
          let sent = 0;
          let frames = 0;
          const burst = () => {
            frames++;
            // Spread over ~1 s: each frame sends its share of the events at once.
            const due = Math.min(events, Math.ceil((events * (performance.now() - t0)) / 1000));
            for (; sent < due; sent++) {
              const a = (sent / events) * 2 * Math.PI;
              const init = { pointerId: 1, pointerType: "mouse", isPrimary: true, buttons: 1, bubbles: true };
              root.dispatchEvent(
                new PointerEvent("pointermove", { ...init, clientX: x + 60 * Math.sin(a), clientY: y + 40 * a }),
              );
            }
            if (sent < events) requestAnimationFrame(burst);
            else resolve(frames);
          };
          requestAnimationFrame(burst);
        }),
      { x: start.x, y: start.y, events },
    );
  await storm(2000); // warm-up: JIT, buffers, the first answers
  await settledScene(page);
  const before = await heap();
  const frames = await storm(10_000);
  const after = await heap();
  await page.mouse.up();
  // Spread over frames, so the app's own frames run between bursts (how long is the machine's business).
  expect(frames).toBeGreaterThan(1);
  // Flat: 10,000 scenes retained would be several MB; allow noise of 1.5 MB.
  expect(after - before).toBeLessThan(1.5e6);
  const last = await currentScene(page);
  expect(last.P).not.toEqual([0.5, 0.5, 1.5]);
  await expectPythonMatches(page); // settles on the last scene's answer
  expect(await currentScene(page)).toEqual(last);
});
