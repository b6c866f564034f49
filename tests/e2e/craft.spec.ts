// The 3D view's craft: the triangle's plane (patch, u/v grid, tinted outside half-planes), the
// drop lines to the floor, the ray drawn differently beyond the plane, labels that never collide,
// and a touch way to move a handle in depth.
import { expect, test, type Page } from "./test";
import cases from "../../web/src/cases/cases.json" with { type: "json" };
import { currentScene, hashOf, openApp, pageErrors, settledScene, type Scene, type Vec3, screen } from "./app";

test.afterEach(({ page }) => expect(pageErrors(page)).toEqual([]));

interface Geometry {
  planeShown: boolean;
  corners: Vec3[] | null;
  normal: Vec3 | null;
  window: { u: [number, number]; v: [number, number] } | null;
  tinted: boolean;
  drops: { name: string; from: Vec3; to: Vec3 }[];
  ray: { name: string; from: Vec3; to: Vec3 }[];
}

const geometry = (page: Page): Promise<Geometry> =>
  page.evaluate(() =>
    (window as unknown as { __raytri: { view: { planeGeometry(): Geometry } } }).__raytri.view.planeGeometry(),
  );

const sub = (a: Vec3, b: Vec3): Vec3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const cross = (a: Vec3, b: Vec3): Vec3 => [
  a[1] * b[2] - a[2] * b[1],
  a[2] * b[0] - a[0] * b[2],
  a[0] * b[1] - a[1] * b[0],
];
const dot = (a: Vec3, b: Vec3) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const unit = (a: Vec3): Vec3 => a.map((x) => x / Math.hypot(...a)) as Vec3;
const close = (a: Vec3, b: Vec3, tol = 1e-5) => a.forEach((x, i) => expect(Math.abs(x - b[i]!)).toBeLessThan(tol));

/** The patch is in the triangle's plane, around the triangle, and its normal is n's direction. */
function expectPlaneOf(g: Geometry, s: Scene): void {
  expect(g.planeShown).toBe(true);
  const n = unit(cross(sub(s.v2, s.v1), sub(s.v3, s.v1)));
  close(g.normal!, n);
  for (const c of g.corners!) expect(Math.abs(dot(sub(c, s.v1), n))).toBeLessThan(1e-5);
  // Centred on the triangle: the corners' mean is the centroid; larger than it: u, v beyond [0, 1].
  const mean = [0, 1, 2].map((i) => g.corners!.reduce((t, c) => t + c[i]!, 0) / 4) as Vec3;
  close(mean, [0, 1, 2].map((i) => (s.v1[i]! + s.v2[i]! + s.v3[i]!) / 3) as Vec3);
  expect(g.window!.u[0]).toBeLessThan(-0.5);
  expect(g.window!.u[1]).toBeGreaterThan(1.5);
}

function expectDropUnder(g: Geometry, name: string, point: Vec3): void {
  const drop = g.drops.find((d) => d.name === name);
  expect(drop, `a drop line from ${name}`).toBeTruthy();
  close(drop!.from, point);
  close(drop!.to, [point[0], point[1], 0]);
}

test("the plane's patch has n's normal; drop lines end under P, the vertices and p", async ({ page }) => {
  await openApp(page);
  const s = await settledScene(page);
  let g = await geometry(page);
  expectPlaneOf(g, s);
  expect(g.tinted).toBe(true);
  expectDropUnder(g, "P", s.P);
  expect(g.drops.map((d) => d.name).sort()).toEqual(["P"]); // the vertices and p lie on the floor

  // The ray: solid from P to the crossing (α = 1.5), faint beyond, dashed behind P.
  const forward = g.ray.find((r) => r.name === "ray-forward")!;
  close(forward.to, [0.65, 0.65, 0]);
  expect(g.ray.map((r) => r.name).sort()).toEqual(["ray-after", "ray-backward", "ray-forward"]);

  // A tilted triangle above the floor, typed: the patch follows its plane.
  for (const [id, x] of [
    ["input-v3-z", "1"],
    ["input-v2-z", "0.5"],
  ] as const) {
    await page.getByTestId(id).fill(x);
    await page.getByTestId(id).press("Enter");
  }
  const tilted = await settledScene(page);
  g = await geometry(page);
  expectPlaneOf(g, tilted);
  expectDropUnder(g, "v3", tilted.v3);
  expectDropUnder(g, "v2", tilted.v2);
  const p = g.drops.find((d) => d.name === "p");
  expect(p, "the crossing, now above the floor, has its drop line").toBeTruthy();

  // A real pointer drag of P: its drop line ends under it.
  const start = (await screen(page, "P"))!;
  await page.mouse.move(start.x, start.y);
  await page.mouse.down();
  for (let i = 1; i <= 8; i++) await page.mouse.move(start.x + 6 * i, start.y - 4 * i);
  await page.mouse.up();
  const moved = await currentScene(page);
  expect(moved.P).not.toEqual(tilted.P);
  expectDropUnder(await geometry(page), "P", moved.P);
});

test("no plane for a degenerate triangle; no crossing, no cut of the ray when parallel", async ({ page }) => {
  await openApp(page, hashOf({ v1: [0, 0, 0], v2: [2, 0, 0], v3: [4, 0, 0], P: [0.5, 0.5, 1], r: [0, 0, -1] }));
  await settledScene(page);
  let g = await geometry(page);
  expect(g.planeShown).toBe(false);
  expect(g.corners).toBeNull();
  expect(g.drops.map((d) => d.name)).toEqual(["P"]);
  expect(g.ray.map((r) => r.name).sort()).toEqual(["ray-backward", "ray-forward"]);

  await page.getByTestId("input-r-x").fill("1");
  await page.getByTestId("input-r-x").press("Enter");
  await page.getByTestId("input-r-z").fill("0");
  await page.getByTestId("input-r-z").press("Enter");
  await page.getByTestId("input-v3-x").fill("0");
  await page.getByTestId("input-v3-x").press("Enter");
  await page.getByTestId("input-v3-y").fill("2");
  await page.getByTestId("input-v3-y").press("Enter");
  const parallel = await settledScene(page);
  expect(parallel.r).toEqual([1, 0, 0]);
  g = await geometry(page);
  expectPlaneOf(g, parallel);
  expect(g.drops.map((d) => d.name)).toEqual(["P"]); // no crossing to drop from
  expect(g.ray.map((r) => r.name).sort()).toEqual(["ray-backward", "ray-forward"]);
});

interface Box {
  label: string;
  left: number;
  top: number;
  right: number;
  bottom: number;
}

/** Waits until the camera has stopped (a case's framing is animated) and a frame is drawn. */
async function still(page: Page): Promise<void> {
  const camera = () =>
    page.evaluate(() =>
      JSON.stringify(
        (window as unknown as { __raytri: { view: { cameraState(): unknown } } }).__raytri.view.cameraState(),
      ),
    );
  let last = await camera();
  await expect
    .poll(async () => {
      await page.waitForTimeout(250);
      const now = await camera();
      const same = now === last;
      last = now;
      return same;
    })
    .toBe(true);
  await page.evaluate(() => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done))));
}

/** Every label box shown in the view, and the shown handles' centres on screen. */
async function labelBoxes(page: Page): Promise<{ boxes: Box[]; handles: { name: string; x: number; y: number }[] }> {
  return page.evaluate(() => {
    const hook = (
      window as unknown as {
        __raytri: {
          view: { screenPosition(n: string): { x: number; y: number } | null };
          store: { settings: { value: { mode: string } } };
        };
      }
    ).__raytri;
    const view = document.querySelector('[data-testid="view"]')!.getBoundingClientRect();
    const boxes = [...document.querySelectorAll<HTMLElement>(".rt-labels .rt-label")]
      .filter((e) => e.style.display !== "none" && getComputedStyle(e).visibility !== "hidden")
      .map((e) => {
        const r = e.getBoundingClientRect();
        return { label: e.dataset.label ?? "", left: r.left, top: r.top, right: r.right, bottom: r.bottom };
      })
      .filter(
        (b) =>
          b.right > b.left && b.right > view.left && b.left < view.right && b.bottom > view.top && b.top < view.bottom,
      );
    const names =
      hook.store.settings.value.mode === "distance" ? ["v1", "v2", "v3", "P"] : ["v1", "v2", "v3", "P", "r"];
    const handles = names.flatMap((name) => {
      const s = hook.view.screenPosition(name);
      return s ? [{ name, ...s }] : [];
    });
    return { boxes, handles };
  });
}

async function expectNoCollisions(page: Page, what: string): Promise<void> {
  await still(page);
  const { boxes, handles } = await labelBoxes(page);
  expect(boxes.length, `${what}: labels shown`).toBeGreaterThan(5);
  const overlaps: string[] = [];
  for (let i = 0; i < boxes.length; i++)
    for (let j = i + 1; j < boxes.length; j++) {
      const [a, b] = [boxes[i]!, boxes[j]!];
      const w = Math.min(a.right, b.right) - Math.max(a.left, b.left);
      const h = Math.min(a.bottom, b.bottom) - Math.max(a.top, b.top);
      if (w > 0.5 && h > 0.5) overlaps.push(`${a.label} × ${b.label}`);
    }
  for (const box of boxes)
    for (const h of handles)
      if (h.x > box.left && h.x < box.right && h.y > box.top && h.y < box.bottom)
        overlaps.push(`${box.label} on ${h.name}`);
  expect(overlaps, `${what}: overlapping labels`).toEqual([]);
}

test("labels never overlap each other nor cover a handle: default, every case, distance mode", async ({ page }) => {
  test.setTimeout(600_000);
  await openApp(page);
  await settledScene(page);
  await expectNoCollisions(page, "default scene");
  await page.getByTestId("tab-gallery").click();
  for (const c of cases) {
    await page.getByTestId(`case-${c.name}`).click();
    await settledScene(page);
    await expectNoCollisions(page, c.name);
  }
  // The known case: "closest" used to cover v2's label when the closest point is v2.
  await page.getByTestId("case-distance-vertex").click();
  await settledScene(page);
  await still(page);
  const { boxes } = await labelBoxes(page);
  expect(boxes.map((b) => b.label)).toEqual(expect.arrayContaining(["closest", "v2"]));
  await openApp(page, "#mode=distance");
  await settledScene(page);
  await expectNoCollisions(page, "distance mode");
});

test("n's label hides when n points straight at the viewer", async ({ page }) => {
  await openApp(page);
  await settledScene(page);
  const shown = () =>
    page.locator('.rt-labels [data-label="n"]').evaluate((e) => (e as HTMLElement).style.display !== "none");
  expect(await shown()).toBe(true);
  await page.evaluate(() =>
    (
      window as unknown as { __raytri: { view: { setCamera(p: number[], t: number[]): void } } }
    ).__raytri.view.setCamera([0.7, 0.6, 8], [0.7, 0.7, 0]),
  );
  await expect.poll(shown).toBe(false);
});

test("the first frame draws the handles alone; the rest of the scene follows by itself", async ({ page }) => {
  // The shader programs each render draws with (a render is one synchronous task of draw calls).
  await page.addInitScript(() => {
    const renders: number[] = [];
    const gl = WebGL2RenderingContext.prototype as unknown as Record<string, (...args: unknown[]) => unknown>;
    let bound: unknown = null;
    let used: Set<unknown> | null = null;
    const useProgram = gl.useProgram!;
    gl.useProgram = function (this: unknown, program: unknown) {
      bound = program;
      return useProgram.call(this, program);
    };
    for (const name of ["drawElements", "drawArrays", "drawElementsInstanced", "drawArraysInstanced"]) {
      const draw = gl[name]!;
      gl[name] = function (this: unknown, ...args: unknown[]) {
        if (!used) {
          used = new Set();
          queueMicrotask(() => {
            renders.push(used!.size);
            used = null;
          });
        }
        used.add(bound);
        return draw.apply(this, args);
      };
    }
    Object.assign(window, { __programsPerRender: renders });
  });
  await openApp(page);
  const renders = () =>
    page.evaluate(() => (window as unknown as { __programsPerRender: number[] }).__programsPerRender);
  const view = "(window.__raytri.view)";
  // On a software renderer every new kind of material costs its first frame ~0.1 s.
  expect((await renders())[0]).toBe(1);
  await expect.poll(() => page.evaluate(`${view}.waitingGroups()`), { timeout: 30_000 }).toBe(0);
  const before = (await renders()).length;
  await page.evaluate(`${view}.capture()`);
  const all = await renders();
  expect(all.length).toBeGreaterThan(before);
  // Triangle, edges, arrow heads, handles, the ray, the grid, the plane, its grid lines and dots, the drops, the crossing.
  expect(all.at(-1)).toBeGreaterThanOrEqual(8);
});

test.describe("on a phone", () => {
  test.use({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true, deviceScaleFactor: 2 });

  type Point = { x: number; y: number };
  async function finger(page: Page, from: Point, to: Point, steps = 10): Promise<void> {
    const cdp = await page.context().newCDPSession(page);
    const at = (t: number) => [{ x: from.x + (to.x - from.x) * t, y: from.y + (to.y - from.y) * t, id: 0 }];
    await cdp.send("Input.dispatchTouchEvent", { type: "touchStart", touchPoints: at(0) });
    for (let s = 1; s <= steps; s++)
      await cdp.send("Input.dispatchTouchEvent", { type: "touchMove", touchPoints: at(s / steps) });
    await cdp.send("Input.dispatchTouchEvent", { type: "touchEnd", touchPoints: [] });
    await cdp.detach();
  }
  const z = async (page: Page, name: string) => Number(await page.getByTestId(`input-${name}-z`).inputValue());
  const xy = async (page: Page, name: string) => [
    await page.getByTestId(`input-${name}-x`).inputValue(),
    await page.getByTestId(`input-${name}-y`).inputValue(),
  ];

  test("a finger on P, then ↕ z: a one-finger drag up raises P's z and nothing else", async ({ page }) => {
    await openApp(page);
    await settledScene(page);
    const toggle = page.getByTestId("depth-toggle");
    await expect(toggle).toBeHidden(); // nothing picked yet
    const p = (await screen(page, "P"))!;
    await finger(page, p, p, 1); // a tap picks P
    await expect(toggle).toBeVisible();
    await toggle.tap();
    await expect(toggle).toHaveAttribute("aria-pressed", "true");
    const before = { z: await z(page, "P"), xy: await xy(page, "P"), scene: await currentScene(page) };
    const start = (await screen(page, "P"))!;
    await finger(page, start, { x: start.x + 15, y: start.y - 60 });
    await expect.poll(() => z(page, "P")).toBeGreaterThan(before.z + 0.2);
    expect(await xy(page, "P")).toEqual(before.xy); // only the height moved
    const after = await settledScene(page);
    expect(after.v1).toEqual(before.scene.v1);
    expect(after.r).toEqual(before.scene.r);
    // Down again, then the toggle off: a drag moves in the plane facing the camera as before.
    const raised = await z(page, "P");
    const now = (await screen(page, "P"))!;
    await finger(page, now, { x: now.x, y: now.y + 30 });
    await expect.poll(() => z(page, "P")).toBeLessThan(raised);
    await toggle.tap();
    await expect(toggle).toHaveAttribute("aria-pressed", "false");
    const flat = (await screen(page, "P"))!;
    const xyBefore = await xy(page, "P");
    await finger(page, flat, { x: flat.x + 40, y: flat.y });
    await expect.poll(() => xy(page, "P")).not.toEqual(xyBefore);
  });

  test("the depth toggle respects locks: a fixed handle is not picked", async ({ page }) => {
    await openApp(page, "#lock=P");
    await settledScene(page);
    const p = (await screen(page, "P"))!;
    await finger(page, p, p, 1);
    await expect(page.getByTestId("depth-toggle")).toBeHidden();
    const v2 = (await screen(page, "v2"))!;
    await finger(page, v2, v2, 1);
    await expect(page.getByTestId("depth-toggle")).toBeVisible();
  });
});
