// The plane's pure helpers: the clip of the (u, v) window to an outside half-plane, the window's
// size, and the axes' lengths (no WebGL needed).
import { describe, expect, it } from "vitest";
import { clipHalfPlane, planeWindow } from "../../web/src/view/plane";
import { axisLengths } from "../../web/src/view/axes";

const square: [number, number][] = [
  [-1, -1],
  [2, -1],
  [2, 2],
  [-1, 2],
];
const area = (p: [number, number][]) =>
  Math.abs(p.reduce((s, a, i) => s + a[0] * p[(i + 1) % p.length]![1] - p[(i + 1) % p.length]![0] * a[1], 0)) / 2;

describe("clipHalfPlane", () => {
  it("cuts u < 0 out of the window as a strip", () => {
    const strip = clipHalfPlane(square, [-1, 0], 0);
    expect(area(strip)).toBeCloseTo(3); // 1 wide, 3 tall
    for (const [u] of strip) expect(u).toBeLessThanOrEqual(0);
  });
  it("cuts u + v > 1 as the corner beyond the third edge", () => {
    const corner = clipHalfPlane(square, [1, 1], 1);
    for (const [u, v] of corner) expect(u + v).toBeGreaterThanOrEqual(1 - 1e-12);
    expect(area(corner)).toBeCloseTo(9 - 4.5); // the square less the part u + v ≤ 1 (a 3-by-3 half)
  });
  it("keeps nothing of a window wholly on the other side", () => {
    expect(clipHalfPlane(square, [1, 0], 5)).toEqual([]);
  });
});

describe("planeWindow", () => {
  const base = { v1: [0, 0, 0], v2: [2, 0, 0], v3: [0, 2, 0], r: [0, 0, -1] } as const;
  it("is centred on the centroid and larger than the triangle", () => {
    const w = planeWindow({ ...base, P: [0.5, 0.5, 1.5] } as never)!;
    expect((w.u[0] + w.u[1]) / 2).toBeCloseTo(1 / 3);
    expect((w.v[0] + w.v[1]) / 2).toBeCloseTo(1 / 3);
    expect(w.u[0]).toBeLessThan(-0.5);
    expect(w.u[1]).toBeGreaterThan(1.5);
  });
  it("grows to take in P's foot, within a limit", () => {
    const near = planeWindow({ ...base, P: [0.5, 0.5, 1.5] } as never)!;
    const far = planeWindow({ ...base, P: [5, 0.5, 1] } as never)!;
    expect(far.u[1]).toBeGreaterThan(2.5); // P's foot has u = 2.5
    expect(far.u[1] - far.u[0]).toBeGreaterThan(near.u[1] - near.u[0]);
    const huge = planeWindow({ ...base, P: [1e6, 0, 1] } as never)!;
    expect(huge.u[1] - huge.u[0]).toBeLessThanOrEqual(8);
  });
  it("is null for a degenerate triangle", () => {
    expect(planeWindow({ ...base, v3: [4, 0, 0], P: [0, 0, 1] } as never)).toBeNull();
  });
});

describe("axisLengths", () => {
  it("reaches past the scene, at least 3", () => {
    const s = { v1: [0, 0, 0], v2: [2, 0, 0], v3: [0, 2, 0], P: [0.5, 0.5, 1.5], r: [0.1, 0.1, -1] } as never;
    expect(axisLengths(s)).toEqual([3, 3, 3]);
    const far = { v1: [7, 0, 0], v2: [2, 0, 0], v3: [0, 2, 0], P: [0.5, 0.5, 4.6], r: [0, 0, -1] } as never;
    expect(axisLengths(far)).toEqual([8, 3, 6]);
  });
});
