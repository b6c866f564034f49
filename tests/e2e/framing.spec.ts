// Framing: a scene that arrives from outside a drag (a case, a typed coordinate, a link) is
// framed so every handle is on the canvas and none sits under the "Reset view" button.
import { expect, test, type Page } from "./test";
import cases from "../../web/src/cases/cases.json" with { type: "json" };
import { hashOf, openApp, pageErrors, settledScene } from "./app";

test.afterEach(({ page }) => expect(pageErrors(page)).toEqual([]));

const HANDLES = ["v1", "v2", "v3", "P", "r"] as const;

/** Which handles are off the canvas or under the Reset view button (empty: all framed). */
async function unframed(page: Page): Promise<string[]> {
  return page.evaluate(
    (names) => {
      type Hooks = { view: { screenPosition(n: string): { x: number; y: number } | null } };
      const view = (window as unknown as { __raytri: Hooks }).__raytri.view;
      const canvas = document.querySelector('[data-testid="view"] canvas')!.getBoundingClientRect();
      const reset = document.querySelector('[data-testid="reset-view"]')!.getBoundingClientRect();
      const bad: string[] = [];
      for (const name of names) {
        const s = view.screenPosition(name);
        // r's tip hides in distance mode, but it stays framed anyway.
        const inside = s && s.x > canvas.left && s.x < canvas.right && s.y > canvas.top && s.y < canvas.bottom;
        const under =
          s && s.x >= reset.left - 8 && s.x <= reset.right + 8 && s.y >= reset.top - 8 && s.y <= reset.bottom + 8;
        if (!inside || under) bad.push(`${name} at ${s ? `${Math.round(s.x)},${Math.round(s.y)}` : "behind"}`);
      }
      return bad;
    },
    HANDLES as unknown as string[],
  );
}

for (const size of [
  { width: 1280, height: 800 },
  { width: 390, height: 844 },
]) {
  test(`every gallery case frames every handle at ${size.width}×${size.height}`, async ({ page }) => {
    await page.setViewportSize(size);
    await page.emulateMedia({ reducedMotion: "reduce" });
    await openApp(page);
    await page.getByTestId("tab-gallery").click();
    for (const c of cases) {
      await page.getByTestId(`case-${c.name}`).click();
      await settledScene(page);
      await expect.poll(() => unframed(page), { message: c.name }).toEqual([]);
    }
  });
}

test("a typed coordinate and a pasted link are framed too (with a short tween)", async ({ page }) => {
  await openApp(page);
  await page.getByTestId("input-P-x").fill("9");
  await page.getByTestId("input-P-x").press("Enter");
  await settledScene(page);
  await expect.poll(() => unframed(page)).toEqual([]);
  await page.evaluate(
    (hash) => (location.hash = hash),
    hashOf({ v1: [-6, -6, 0], v2: [-4, -6, 0], v3: [-6, -4, 0], P: [-5.5, -5.5, 4], r: [0, 0, -1] }),
  );
  await settledScene(page);
  await expect.poll(() => unframed(page)).toEqual([]);
});

test("a drag does not move the camera", async ({ page }) => {
  await openApp(page);
  const before = await page.evaluate(() => (window as any).__raytri.view.cameraState());
  await page.evaluate(() => (window as any).__raytri.actions.setHandle("P", [0.6, 0.4, 1.5]));
  await settledScene(page);
  await page.waitForTimeout(600);
  expect(await page.evaluate(() => (window as any).__raytri.view.cameraState())).toEqual(before);
});
