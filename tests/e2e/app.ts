// Shared helpers for the page tests: open the app, wait for Python, read the test hooks.
import { expect, type Page } from "@playwright/test";
import { cramer, type Scene } from "./scene-math";

export { cramer, hashOf, prng, type Scene, type Vec3 } from "./scene-math";

export async function openApp(page: Page, hash = ""): Promise<void> {
  const errors: string[] = [];
  page.on("pageerror", (err) => errors.push(String(err)));
  await page.goto(`./${hash}`);
  await expect(page.getByTestId("engine")).toHaveAttribute("data-state", "ready", { timeout: 60_000 });
  // Every test ends by checking no uncaught error reached the page.
  (page as Page & { __errors?: string[] }).__errors = errors;
}

export const pageErrors = (page: Page): string[] => (page as Page & { __errors?: string[] }).__errors ?? [];

/** Where a handle is drawn, in the page's CSS pixels (the view's test hook). */
export const screen = (page: Page, name: string): Promise<{ x: number; y: number }> =>
  page.evaluate(
    (n) =>
      (
        window as unknown as { __raytri: { view: { screenPosition(n: string): { x: number; y: number } } } }
      ).__raytri.view.screenPosition(n),
    name,
  );

/** The scene the store holds right now. */
export const currentScene = (page: Page): Promise<Scene> =>
  page.evaluate(
    () => (window as unknown as { __raytri: { store: { scene: { value: Scene } } } }).__raytri.store.scene.value,
  );

/** Waits until the panels show Python's answer for the current scene, then returns it. */
export async function settledScene(page: Page): Promise<Scene> {
  const verdict = page.getByTestId("verdict");
  await expect(verdict).toHaveAttribute("data-current", "true");
  const scene = await currentScene(page);
  // Compared as JSON, the hook's own form (it writes −0 as 0).
  expect(await verdict.getAttribute("data-scene")).toBe(JSON.stringify(scene));
  return scene;
}

/** A hook's data-value, parsed; −0 reads as 0 (numpy writes −0.0 for negated zeros). */
export async function value(page: Page, testid: string): Promise<unknown> {
  const raw = await page.getByTestId(testid).getAttribute("data-value");
  if (raw === null || raw === "") return null;
  return JSON.parse(raw, (_key, x: unknown) => (typeof x === "number" && x === 0 ? 0 : x));
}

export async function numbers(page: Page): Promise<{ alpha: number; u: number; v: number }> {
  return {
    alpha: (await value(page, "alpha")) as number,
    u: (await value(page, "u")) as number,
    v: (await value(page, "v")) as number,
  };
}

export function expectClose(actual: number, expected: number, tol = 1e-9): void {
  expect(Math.abs(actual - expected)).toBeLessThanOrEqual(tol * Math.max(1, Math.abs(expected)));
}

/** Waits for Python's answer to the current scene and checks α, u, v against Cramer's rule. */
export async function expectPythonMatches(page: Page): Promise<void> {
  const expected = cramer(await settledScene(page));
  const got = await numbers(page);
  expectClose(got.alpha, expected.alpha);
  expectClose(got.u, expected.u);
  expectClose(got.v, expected.v);
}
