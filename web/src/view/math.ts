// Pure helpers of the view (no three.js, no DOM), so they are unit-tested in
// tests/unit/view-math.test.ts. None of them is the intersection: the answer comes from Python.
import { snapMoved } from "../state/precision";
import { valueAtPosition, type HandleName, type Scene, type Vec3 } from "../state/scene";

/**
 * The parameter t of the point L(t) = lineOrigin + t·lineDir on a line that is closest to a ray
 * (rayOrigin + s·rayDir, s ≥ 0 is not enforced: the pointer ray through the camera). Used by the
 * axis-constrained drag. null when the two directions are (nearly) parallel, so the closest point
 * is not defined; the caller then keeps the handle where it is.
 */
export function closestOnLineToRay(lineOrigin: Vec3, lineDir: Vec3, rayOrigin: Vec3, rayDir: Vec3): number | null {
  const w = sub(lineOrigin, rayOrigin);
  const a = dot(lineDir, lineDir);
  const b = dot(lineDir, rayDir);
  const c = dot(rayDir, rayDir);
  const d = dot(lineDir, w);
  const e = dot(rayDir, w);
  const denom = a * c - b * b;
  if (!(a > 0 && c > 0) || denom <= 1e-9 * a * c) return null;
  return (b * e - c * d) / denom;
}

/**
 * World units per CSS pixel at `distance` in front of a perspective camera with vertical field
 * of view `fovDeg` (degrees), drawn `viewportHeight` CSS pixels tall. Used to keep handles and
 * arrow heads a constant size on screen and to map pointer motion to depth.
 */
export function worldPerPixel(distance: number, fovDeg: number, viewportHeight: number): number {
  const h = Math.max(1, viewportHeight);
  return (2 * Math.max(distance, 1e-6) * Math.tan((fovDeg * Math.PI) / 360)) / h;
}

/**
 * The camera distance at which a sphere of `radius` fits the view (perspective, vertical field
 * of view `fovDeg`, width/height `aspect`), with a `margin` factor around it.
 */
export function fitDistance(radius: number, fovDeg: number, aspect: number, margin = 1.15): number {
  const vHalf = (fovDeg * Math.PI) / 360;
  const hHalf = Math.atan(Math.tan(vHalf) * Math.max(aspect, 1e-3));
  const half = Math.min(vHalf, hHalf);
  return (Math.max(radius, 1e-3) * margin) / Math.sin(half);
}

/**
 * The part of a view `height` px tall left to frame in: `edge` px below the top and `band` px
 * above the bottom (where the hint and "Reset view" sit). Returns its height, the vertical field
 * of view (degrees) it spans for a camera of `fovDeg`, and how many px its centre lies above the
 * view's centre.
 */
export function frameBox(
  height: number,
  fovDeg: number,
  edge: number,
  band: number,
): { safeHeight: number; fovDeg: number; raise: number } {
  const h = Math.max(1, height);
  const bottom = Math.max(edge, band);
  const safeHeight = Math.max(1, h - edge - bottom);
  const half = Math.atan((Math.tan((fovDeg * Math.PI) / 360) * safeHeight) / h);
  return { safeHeight, fovDeg: (half * 360) / Math.PI, raise: (bottom - edge) / 2 };
}

/** Centre and radius of a sphere around points (centre of their bounding box). */
export function boundingSphere(points: readonly Vec3[]): { center: Vec3; radius: number } {
  if (points.length === 0) return { center: [0, 0, 0], radius: 1 };
  const lo = [Infinity, Infinity, Infinity];
  const hi = [-Infinity, -Infinity, -Infinity];
  for (const p of points) {
    for (let i = 0; i < 3; i++) {
      lo[i] = Math.min(lo[i]!, p[i]!);
      hi[i] = Math.max(hi[i]!, p[i]!);
    }
  }
  const center: Vec3 = [(lo[0]! + hi[0]!) / 2, (lo[1]! + hi[1]!) / 2, (lo[2]! + hi[2]!) / 2];
  let radius = 0;
  for (const p of points) radius = Math.max(radius, Math.hypot(...sub(p, center)));
  return { center, radius: Math.max(radius, 0.5) };
}

/**
 * A readable length for the displayed normal: half the square root of |n| (|n| is twice the
 * triangle's area, so this scales like an edge), or 0 when the triangle is degenerate.
 */
export function normalDisplayLength(n: Vec3, e12: Vec3, e13: Vec3): number {
  const len = Math.hypot(...n);
  const scale = dot(e12, e12) + dot(e13, e13);
  if (!(len > 1e-9 * scale) || !Number.isFinite(len)) return 0;
  return 0.5 * Math.sqrt(len);
}

/** e12 × e13 for display only (the normal arrow); Python's answer is never derived from it. */
export function cross(a: Vec3, b: Vec3): Vec3 {
  return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
}

export const sub = (a: Vec3, b: Vec3): Vec3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
export const dot = (a: Vec3, b: Vec3): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];

/**
 * The value a drag of `name` to `position` stands for (the point itself, or r for the ray's
 * tip), with the coordinates that moved rounded to `step`, so links stay short and free of float
 * noise like 0.09999999999999998; coordinates that did not move keep their exact old value.
 * Whether the value is allowed (r ≠ 0, locks) is the actions' business.
 */
export function draggedValue(scene: Scene, name: HandleName, position: Vec3, step: number): Vec3 {
  return snapMoved(scene[name], valueAtPosition(scene, name, position), step);
}

/** A rounding step of one decade at or below `worldPerPixel`: finer than a pixel, never noisy. */
export function snapStep(worldPerPixel: number): number {
  if (!(worldPerPixel > 0) || !Number.isFinite(worldPerPixel)) return 1e-3;
  return 10 ** Math.floor(Math.log10(worldPerPixel));
}
