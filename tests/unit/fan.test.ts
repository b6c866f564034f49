import { describe, expect, it } from "vitest";
import { coneSpread, decodeFan, fanRays } from "../../web/src/state/fan";
import { DEFAULT_SCENE } from "../../web/src/state/scene";

const dot = (a: ArrayLike<number>, b: ArrayLike<number>) => a[0]! * b[0]! + a[1]! * b[1]! + a[2]! * b[2]!;

describe("fanRays", () => {
  it("gives N directions of length ≥ |r|, all within the cone around r", () => {
    const rays = fanRays(DEFAULT_SCENE, 1000);
    expect(rays.length).toBe(3000);
    const r = DEFAULT_SCENE.r;
    const lr = Math.hypot(...r);
    const axis = r.map((x) => x / lr);
    const spread = coneSpread(DEFAULT_SCENE, axis as unknown as [number, number, number]);
    for (let k = 0; k < 1000; k++) {
      const d = rays.subarray(3 * k, 3 * k + 3);
      const along = dot(d, axis);
      expect(along).toBeCloseTo(lr, 12);
      const across = Math.sqrt(dot(d, d) - along * along);
      expect(across / along).toBeLessThanOrEqual(spread + 1e-12);
    }
  });

  it("is deterministic and covers the triangle seen from P", () => {
    expect(fanRays(DEFAULT_SCENE, 50)).toEqual(fanRays(DEFAULT_SCENE, 50));
    // The default triangle's vertices subtend up to tan ≈ 1.04 from P around r; 1.25 × that.
    const spread = coneSpread(DEFAULT_SCENE, [0, 0, -1]);
    expect(spread).toBeGreaterThan(1);
    expect(spread).toBeLessThanOrEqual(3);
  });

  it("opens as wide as allowed when a vertex is behind P", () => {
    const scene = { ...DEFAULT_SCENE, P: [0, 0, 1] as const, r: [1, 0, 0] as const };
    expect(coneSpread(scene, [1, 0, 0])).toBe(3);
  });
});

describe("decodeFan", () => {
  it("reads raytri.fan.layout and counts the codes", () => {
    const n = 4;
    const buffer = new ArrayBuffer(38 * n);
    new Float64Array(buffer, 8 * n, n).set([0.1, -0.5, 0.2, 0.9]); // u
    new Uint8Array(buffer, 36 * n, n).set([0, 1, 3, 4]); // code
    new Uint8Array(buffer, 37 * n, n).set([0, 0, 1, 0]); // behind
    new Float32Array(buffer, 24 * n, 3 * n).set([1, 2, 3], 3); // point of ray 1
    const fan = decodeFan(buffer, n, DEFAULT_SCENE, 2);
    expect(Array.from(fan.u)).toEqual([0.1, -0.5, 0.2, 0.9]);
    expect(Array.from(fan.point.subarray(3, 6))).toEqual([1, 2, 3]);
    expect(fan.counts).toEqual({
      inside: 1,
      "u < 0": 1,
      "v < 0": 0,
      "u + v > 1": 1,
      parallel: 1,
      degenerate: 0,
    });
    expect(fan.behind[2]).toBe(1);
  });

  it("refuses a buffer of the wrong size", () => {
    expect(() => decodeFan(new ArrayBuffer(10), 1, DEFAULT_SCENE, 0)).toThrow(/38/);
  });
});
