// Pure geometry of the flat drawing (no DOM), unit-tested in tests/unit/flat-geometry.test.ts.
// Two orthographic views share one horizontal axis a, as a plan and an elevation do: the
// face-on view (along −n, the lecture's "more convenient view") draws (a, b), the side view
// draws (a, n̂) with the triangle's plane edge-on as a line. Display only: every answer
// (α, u, v, the crossing) comes from Python.
import type { Vec3 } from "../../state/scene";
import { cross, dot, sub } from "../math";

export interface PlaneFrame {
  /** The triangle's centroid: the origin of both drawings. */
  origin: Vec3;
  /** Right in both drawings (in the plane). */
  a: Vec3;
  /** Up in the face-on drawing (in the plane); a × b = n̂. */
  b: Vec3;
  /** The unit normal, towards the viewer of the face-on drawing and up in the side view. */
  n: Vec3;
  /** The triangle has no plane (collinear or coincident vertices): the x–y plane is drawn instead. */
  degenerate: boolean;
}

const scale = (v: Vec3, s: number): Vec3 => [v[0] * s, v[1] * s, v[2] * s];
const add = (a: Vec3, b: Vec3): Vec3 => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
const unit = (v: Vec3): Vec3 => scale(v, 1 / Math.hypot(...v));
/** v without its part along the unit vector n. */
const inPlane = (v: Vec3, n: Vec3): Vec3 => sub(v, scale(n, dot(v, n)));

/**
 * The drawing's frame for a triangle: n̂ = e12 × e13 / |e12 × e13|, b = world z (else world y,
 * for a nearly horizontal triangle) projected into the plane, a = b × n̂. So a steep triangle
 * is drawn with z up, and the default one, in z = 0 seen from above, exactly as the x–y plane.
 */
export function planeFrame(v1: Vec3, v2: Vec3, v3: Vec3): PlaneFrame {
  const origin = scale(add(add(v1, v2), v3), 1 / 3);
  const e12 = sub(v2, v1);
  const e13 = sub(v3, v1);
  const normal = cross(e12, e13);
  const size = dot(e12, e12) + dot(e13, e13);
  const length = Math.hypot(...normal);
  if (!(length > 1e-12 * size) || !Number.isFinite(length))
    return { origin, a: [1, 0, 0], b: [0, 1, 0], n: [0, 0, 1], degenerate: true };
  const n = scale(normal, 1 / length);
  const z = inPlane([0, 0, 1], n);
  const b = unit(Math.hypot(...z) > 0.5 ? z : inPlane([0, 1, 0], n));
  return { origin, a: cross(b, n), b, n, degenerate: false };
}

/** A point's coordinates in the frame: [along a, along b, height along n̂]. */
export function toFrame(frame: PlaneFrame, p: Vec3): Vec3 {
  const d = sub(p, frame.origin);
  return [dot(d, frame.a), dot(d, frame.b), dot(d, frame.n)];
}

/** The world point with frame coordinates [s, t, h]. */
export function fromFrame(frame: PlaneFrame, [s, t, h]: Vec3): Vec3 {
  return add(frame.origin, add(add(scale(frame.a, s), scale(frame.b, t)), scale(frame.n, h)));
}

/** Whether two frames draw alike (same axes), so a fit may be kept. */
export function sameAxes(f: PlaneFrame, g: PlaneFrame, tol = 1e-9): boolean {
  return [f.a, f.b, f.n].every((v, i) => Math.hypot(...sub(v, [g.a, g.b, g.n][i]!)) < tol);
}

/** Where the two drawings go in the SVG (pixels, y down) and how large a world unit is. */
export interface FlatLayout {
  /** Pixels per world unit, the same in both drawings so they line up. */
  k: number;
  /** The pixel x of s = 0 (both drawings). */
  x0: number;
  /** The pixel y of t = 0 in the face-on drawing and of h = 0 in the side view. */
  faceY0: number;
  sideY0: number;
  face: { top: number; height: number };
  side: { top: number; height: number };
  width: number;
  height: number;
}

export interface FitOptions {
  width: number;
  height: number;
  /** Pixels above each drawing for its caption. */
  caption: number;
  /** Pixels kept free around the points (handles, labels). */
  margin: number;
  /** Draw the side view (false: too little height for two drawings, the face-on one takes it all). */
  side?: boolean;
}

/**
 * Fits the points (frame coordinates) into a drawing `width` × `height`: the face-on view on
 * top, the side view below it, one scale for both, each as tall as its content needs, the spare
 * height shared out. A span shorter than a fifth of the widest (a flat side view) is widened.
 */
export function fitLayout(
  points: readonly Vec3[],
  { width, height, caption, margin, side: withSide = true }: FitOptions,
): FlatLayout {
  // h always spans 0: the side view shows the plane itself.
  const lo = [Infinity, Infinity, 0];
  const hi = [-Infinity, -Infinity, 0];
  for (const p of points) {
    for (let i = 0; i < 3; i++) {
      if (!Number.isFinite(p[i]!)) continue;
      lo[i] = Math.min(lo[i]!, p[i]!);
      hi[i] = Math.max(hi[i]!, p[i]!);
    }
  }
  for (let i = 0; i < 2; i++) if (!(lo[i]! <= hi[i]!)) [lo[i], hi[i]] = [-1, 1];
  const widest = Math.max(hi[0]! - lo[0]!, hi[1]! - lo[1]!, hi[2]! - lo[2]!, 1e-9);
  for (let i = 0; i < 3; i++) {
    const short = widest / 5 - (hi[i]! - lo[i]!);
    if (short <= 0) continue;
    lo[i] = lo[i]! - short / 2;
    hi[i] = hi[i]! + short / 2;
  }
  const [ds, dt] = [hi[0]! - lo[0]!, hi[1]! - lo[1]!];
  const dh = withSide ? hi[2]! - lo[2]! : 0;
  const usableW = Math.max(1, width - 2 * margin);
  const usableH = Math.max(1, height - (withSide ? 2 * caption + 4 * margin : caption + 2 * margin));
  const k = Math.min(usableW / ds, usableH / (dt + dh));
  const spare = Math.max(0, usableH - k * (dt + dh));
  const faceH = k * dt + 2 * margin + spare * (dt / (dt + dh));
  const sideH = withSide ? k * dh + 2 * margin + spare * (dh / (dt + dh)) : 0;
  const face = { top: caption, height: faceH };
  const side = { top: withSide ? caption + faceH + caption : height, height: sideH };
  const x0 = width / 2 - (k * (lo[0]! + hi[0]!)) / 2;
  // Centred in its box; pixel y grows downwards, t and h upwards.
  const faceY0 = face.top + faceH / 2 + (k * (lo[1]! + hi[1]!)) / 2;
  const sideY0 = side.top + sideH / 2 + (k * (lo[2]! + hi[2]!)) / 2;
  return { k, x0, faceY0, sideY0, face, side, width, height };
}

/** Frame coordinates → pixels in the face-on drawing. */
export const facePx = (L: FlatLayout, [s, t]: Vec3): [number, number] => [L.x0 + L.k * s, L.faceY0 - L.k * t];
/** Frame coordinates → pixels in the side view. */
export const sidePx = (L: FlatLayout, [s, , h]: Vec3): [number, number] => [L.x0 + L.k * s, L.sideY0 - L.k * h];

/**
 * The world point a handle at world `start` is dragged to when the pointer moves (dx, dy)
 * pixels in one drawing: in the face-on view along a and b (its height above the plane kept),
 * in the side view along a and n̂ (its place across the plane kept).
 */
export function draggedTo(
  frame: PlaneFrame,
  L: FlatLayout,
  view: "face" | "side",
  start: Vec3,
  dx: number,
  dy: number,
): Vec3 {
  const [s, t, h] = toFrame(frame, start);
  const ds = dx / L.k;
  const dv = -dy / L.k;
  return fromFrame(frame, view === "face" ? [s + ds, t + dv, h] : [s + ds, t, h + dv]);
}

/** Whether every point lies inside the layout's drawings (with `inset` pixels to spare). */
export function fits(L: FlatLayout, points: readonly Vec3[], inset: number): boolean {
  return points.every((p) => {
    const [x, y] = facePx(L, p);
    const [, ys] = sidePx(L, p);
    const inX = x >= inset && x <= L.width - inset;
    const inFace = y >= L.face.top + inset && y <= L.face.top + L.face.height - inset;
    const inSide = L.side.height === 0 || (ys >= L.side.top + inset && ys <= L.side.top + L.side.height - inset);
    return inX && inFace && inSide;
  });
}
