// The ray fan (mode=fan): N rays from P in a cone around r, and Python's answer for all of them
// (raytri.fan.fan_bytes, one vectorised numpy solve), decoded into typed arrays.
import type { Scene, Vec3 } from "./scene";

/** raytri.many's codes, in code order: which of the lecture's tests a crossing failed first. */
export const FAN_CODES = ["inside", "u < 0", "v < 0", "u + v > 1", "parallel", "degenerate"] as const;
export type FanCode = (typeof FAN_CODES)[number];

export interface FanResult {
  /** The scene these rays were shot in (compare with store.scene to know if it is current). */
  scene: Scene;
  count: number;
  /** The cone half-angle it was shot with (null: fitted to the triangle). */
  cone: number | null;
  alpha: Float64Array;
  u: Float64Array;
  v: Float64Array;
  /** The crossings with the triangle's plane, x y z per ray (NaN where there is none). */
  point: Float32Array;
  /** An index into FAN_CODES per ray. */
  code: Uint8Array;
  /** 1 where the plane is crossed behind P (α < 0). */
  behind: Uint8Array;
  /** How many rays got each code. */
  counts: Record<FanCode, number>;
  /** Time Python spent, in milliseconds. */
  ms: number;
}

/** The golden angle: consecutive rays turn by it, so any N fills the cone evenly. */
const GOLDEN_ANGLE = Math.PI * (3 - Math.sqrt(5));
const MIN_SPREAD = 0.05;
const MAX_SPREAD = 3;

/**
 * N directions as 3N float64: a cone around r (a Vogel spiral on the disc at distance |r|) of
 * half-angle `cone` degrees, or by default wide enough to cover the triangle as seen from P, so
 * the fan shows hits and every kind of miss.
 */
export function fanRays(scene: Scene, count: number, cone: number | null = null): Float64Array {
  const { r } = scene;
  const length = Math.hypot(...r);
  const axis = r.map((x) => x / length) as unknown as Vec3;
  const [e1, e2] = perpendiculars(axis);
  const spread = cone === null ? coneSpread(scene, axis) : Math.tan((cone * Math.PI) / 180);
  const out = new Float64Array(count * 3);
  for (let k = 0; k < count; k++) {
    const radius = spread * Math.sqrt((k + 0.5) / count);
    const c = radius * Math.cos(k * GOLDEN_ANGLE);
    const s = radius * Math.sin(k * GOLDEN_ANGLE);
    for (let i = 0; i < 3; i++) out[3 * k + i] = length * (axis[i]! + c * e1[i]! + s * e2[i]!);
  }
  return out;
}

/** The cone's tan(half-angle): 1.25 × the widest vertex seen from P, within [0.05, 3]. */
export function coneSpread(scene: Scene, axis: Vec3): number {
  let widest = MIN_SPREAD;
  for (const vertex of [scene.v1, scene.v2, scene.v3]) {
    const d = [vertex[0] - scene.P[0], vertex[1] - scene.P[1], vertex[2] - scene.P[2]];
    const along = d[0]! * axis[0] + d[1]! * axis[1] + d[2]! * axis[2];
    if (along <= 0) return MAX_SPREAD; // a vertex beside or behind P: as wide as allowed
    const across = Math.sqrt(Math.max(0, d[0]! ** 2 + d[1]! ** 2 + d[2]! ** 2 - along * along));
    widest = Math.max(widest, across / along);
  }
  return Math.min(MAX_SPREAD, 1.25 * widest);
}

/** The half-angle in degrees of the cone fitted to the triangle (what cone=null shoots). */
export const fittedConeDegrees = (scene: Scene): number =>
  (Math.atan(coneSpread(scene, normalize(scene.r))) * 180) / Math.PI;

/** Two unit vectors perpendicular to the unit vector `a` and to each other. */
function perpendiculars(a: Vec3): [Vec3, Vec3] {
  const helper: Vec3 = Math.abs(a[0]) < 0.9 ? [1, 0, 0] : [0, 1, 0];
  const e1 = normalize(cross(a, helper));
  return [e1, cross(a, e1)];
}

const cross = (a: Vec3, b: Vec3): Vec3 => [
  a[1] * b[2] - a[2] * b[1],
  a[2] * b[0] - a[0] * b[2],
  a[0] * b[1] - a[1] * b[0],
];

function normalize(a: Vec3): Vec3 {
  const l = Math.hypot(...a);
  return [a[0] / l, a[1] / l, a[2] / l];
}

/** Read raytri.fan.layout(N): α u v float64, point float32 ×3, code and behind uint8. */
export function decodeFan(
  buffer: ArrayBuffer,
  count: number,
  scene: Scene,
  ms: number,
  cone: number | null = null,
): FanResult {
  if (buffer.byteLength !== 38 * count)
    throw new Error(`the fan answer has ${buffer.byteLength} bytes, not ${38 * count}`);
  const code = new Uint8Array(buffer, 36 * count, count);
  const counts = Object.fromEntries(FAN_CODES.map((name) => [name, 0])) as Record<FanCode, number>;
  for (let i = 0; i < count; i++) counts[FAN_CODES[code[i]!] ?? "degenerate"]++;
  return {
    scene,
    count,
    cone,
    alpha: new Float64Array(buffer, 0, count),
    u: new Float64Array(buffer, 8 * count, count),
    v: new Float64Array(buffer, 16 * count, count),
    point: new Float32Array(buffer, 24 * count, 3 * count),
    code,
    behind: new Uint8Array(buffer, 37 * count, count),
    counts,
    ms,
  };
}
