// The scene helpers every browser suite shares (Playwright's and the Firefox one): the scene's
// link, an independent answer by Cramer's rule, a seeded PRNG. Nothing here drives a browser.
export type Vec3 = [number, number, number];
export interface Scene {
  v1: Vec3;
  v2: Vec3;
  v3: Vec3;
  P: Vec3;
  r: Vec3;
}

export const hashOf = (s: Partial<Scene>): string =>
  "#" +
  Object.entries(s)
    .map(([k, v]) => `${k}=${(v as Vec3).join(",")}`)
    .join("&");

/** An independent answer for the test's expectations: Cramer's rule in plain JS. */
export function cramer(s: Scene): { alpha: number; u: number; v: number } {
  const sub = (a: Vec3, b: Vec3): Vec3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
  const e12 = sub(s.v2, s.v1);
  const e13 = sub(s.v3, s.v1);
  const rhs = sub(s.P, s.v1);
  const negR: Vec3 = [-s.r[0], -s.r[1], -s.r[2]];
  const det3 = (a: Vec3, b: Vec3, c: Vec3) =>
    a[0] * (b[1] * c[2] - b[2] * c[1]) - b[0] * (a[1] * c[2] - a[2] * c[1]) + c[0] * (a[1] * b[2] - a[2] * b[1]);
  const d = det3(negR, e12, e13);
  return { alpha: det3(rhs, e12, e13) / d, u: det3(negR, rhs, e13) / d, v: det3(negR, e12, rhs) / d };
}

/** mulberry32: a tiny seeded PRNG, so every run tries the same inputs. */
export function prng(seed: number): () => number {
  return () => {
    seed = (seed + 0x6d2b79f5) | 0;
    let t = Math.imul(seed ^ (seed >>> 15), 1 | seed);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}
