// Pure helpers of the (u, v) inset: the map between (u, v) and the inset's pixels, and the
// input move that carries P parallel to the triangle's plane. Unit-tested; none of them is an
// answer (u, v always come from Python).
import { snapMoved } from "../state/precision";
import type { Vec3 } from "../state/scene";

/** The (u, v) window the inset shows: the reference triangle with room around it. */
export const UV_MIN = -0.75;
export const UV_MAX = 1.75;
/** The inset's drawing size in SVG units (square). */
export const UV_SIZE = 240;

const span = UV_MAX - UV_MIN;

/** (u, v) → inset pixels (x right, y down: v grows upward like a textbook plot). */
export const uvToSvg = (u: number, v: number): [number, number] => [
  ((u - UV_MIN) / span) * UV_SIZE,
  UV_SIZE - ((v - UV_MIN) / span) * UV_SIZE,
];

/** Inset pixels → (u, v). */
export const svgToUv = (x: number, y: number): [number, number] => [
  UV_MIN + (x / UV_SIZE) * span,
  UV_MIN + ((UV_SIZE - y) / UV_SIZE) * span,
];

/** A point kept inside the inset (a crossing far away is drawn at the border). */
export const clampUv = (x: number): number => Math.max(UV_MIN, Math.min(UV_MAX, x));

/**
 * P moved parallel to the plane so that its crossing moves by (du, dv): P + du e12 + dv e13,
 * the coordinates that moved rounded to `step` (pick it from the scene's size: dragGrain) so
 * links stay short. r is untouched, so α does not change.
 */
export function moveAlongPlane(P: Vec3, e12: Vec3, e13: Vec3, du: number, dv: number, step = 1e-3): Vec3 {
  const moved: Vec3 = [
    P[0] + du * e12[0] + dv * e13[0],
    P[1] + du * e12[1] + dv * e13[1],
    P[2] + du * e12[2] + dv * e13[2],
  ];
  return snapMoved(P, moved, step);
}
