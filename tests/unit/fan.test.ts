import { execFileSync } from "node:child_process";
import { existsSync } from "node:fs";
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

  it("a chosen half-angle: the widest ray is that far from r", () => {
    const rays = fanRays(DEFAULT_SCENE, 2000, 10);
    const lr = Math.hypot(...DEFAULT_SCENE.r);
    const axis = DEFAULT_SCENE.r.map((x) => x / lr);
    let widest = 0;
    for (let k = 0; k < 2000; k++) {
      const d = rays.subarray(3 * k, 3 * k + 3);
      const along = dot(d, axis);
      widest = Math.max(widest, Math.atan2(Math.sqrt(Math.max(0, dot(d, d) - along * along)), along));
    }
    expect((widest * 180) / Math.PI).toBeLessThanOrEqual(10 + 1e-9);
    expect((widest * 180) / Math.PI).toBeGreaterThan(9.9);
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

describe("the fan's byte layout", () => {
  // decodeFan's offsets are a copy of raytri.fan.layout (Python is the source of truth): proven
  // equal here, for a few N, item by item (byte offset, count and item size).
  const PYTHON = existsSync(".venv/bin/python") ? ".venv/bin/python" : "python3";
  const script =
    "import json, sys\nsys.path.insert(0, 'py')\nfrom raytri.fan import DTYPES, layout\n" +
    "print(json.dumps({n: {k: [o, c, int(DTYPES[k][-1])] for k, (o, c) in layout(n).items()} " +
    "for n in (1, 2, 7, 1000)}))";
  it("equals raytri.fan.layout", () => {
    const python = JSON.parse(execFileSync(PYTHON, ["-c", script], { encoding: "utf8" })) as Record<
      string,
      Record<string, [number, number, number]>
    >;
    for (const [n, parts] of Object.entries(python)) {
      const count = Number(n);
      const total = Math.max(...Object.values(parts).map(([o, c, size]) => o + c * size));
      const fan = decodeFan(new ArrayBuffer(total), count, DEFAULT_SCENE, 0);
      const arrays = { alpha: fan.alpha, u: fan.u, v: fan.v, point: fan.point, code: fan.code, behind: fan.behind };
      expect(Object.keys(arrays).sort()).toEqual(Object.keys(parts).sort());
      for (const [name, [offset, items, size]] of Object.entries(parts)) {
        const array = arrays[name as keyof typeof arrays];
        expect([array.byteOffset, array.length, array.BYTES_PER_ELEMENT], `${name}, N = ${n}`).toEqual([
          offset,
          items,
          size,
        ]);
      }
    }
  }, 60_000);
});
