// The 3D view's craft: the triangle's plane (patch, u/v grid, tinted outside half-planes), the
// drop lines to the floor, the ray drawn differently beyond the plane, labels that never collide,
// and a touch way to move a handle in depth.
import { expect, test, type Page } from "./test";
import { currentScene, hashOf, openApp, pageErrors, settledScene, type Scene, type Vec3 } from "./app";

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

const screen = (page: Page, name: string) =>
  page.evaluate(
    (n) =>
      (
        window as unknown as { __raytri: { view: { screenPosition(n: string): { x: number; y: number } } } }
      ).__raytri.view.screenPosition(n),
    name,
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
