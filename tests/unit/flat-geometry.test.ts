// The flat drawing's geometry (view/flat/geometry.ts): the frame, the shared-axis layout, drags.
import { describe, expect, it } from "vitest";
import {
  draggedTo,
  facePx,
  fitLayout,
  fits,
  fromFrame,
  planeFrame,
  sameAxes,
  sidePx,
  toFrame,
} from "../../web/src/view/flat/geometry";
import type { Vec3 } from "../../web/src/state/scene";

const close = (a: readonly number[], b: readonly number[]) => a.forEach((x, i) => expect(x).toBeCloseTo(b[i]!, 12));
const dot = (a: Vec3, b: Vec3) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];

describe("planeFrame", () => {
  it("draws the default triangle (z = 0, n = +z) as the x–y plane seen from above", () => {
    const f = planeFrame([0, 0, 0], [2, 0, 0], [0, 2, 0]);
    close(f.a, [1, 0, 0]);
    close(f.b, [0, 1, 0]);
    close(f.n, [0, 0, 1]);
    close(f.origin, [2 / 3, 2 / 3, 0]);
    expect(f.degenerate).toBe(false);
  });

  it("mirrors when n flips (v2 and v3 swapped): the view is from the other side", () => {
    const f = planeFrame([0, 0, 0], [0, 2, 0], [2, 0, 0]);
    close(f.n, [0, 0, -1]);
    close(f.a, [-1, 0, 0]);
  });

  it("draws a steep triangle with z up, and its axes are orthonormal with a × b = n̂", () => {
    const f = planeFrame([0, 0, 0], [1, 0, 0.2], [0, 0.3, 2]);
    expect(f.b[2]).toBeGreaterThan(0.5);
    for (const v of [f.a, f.b, f.n]) expect(Math.hypot(...v)).toBeCloseTo(1, 12);
    expect(dot(f.a, f.b)).toBeCloseTo(0, 12);
    expect(dot(f.a, f.n)).toBeCloseTo(0, 12);
    const axb: Vec3 = [
      f.a[1] * f.b[2] - f.a[2] * f.b[1],
      f.a[2] * f.b[0] - f.a[0] * f.b[2],
      f.a[0] * f.b[1] - f.a[1] * f.b[0],
    ];
    close(axb, f.n);
  });

  it("falls back to the x–y plane for a degenerate triangle", () => {
    const f = planeFrame([0, 0, 0], [1, 1, 1], [2, 2, 2]);
    expect(f.degenerate).toBe(true);
    close(f.n, [0, 0, 1]);
  });

  it("toFrame and fromFrame are inverse; the vertices have height 0", () => {
    const v: Vec3[] = [
      [1, 2, 3],
      [4, -1, 0.5],
      [0, 3, -2],
    ];
    const f = planeFrame(v[0]!, v[1]!, v[2]!);
    for (const p of v) expect(toFrame(f, p)[2]).toBeCloseTo(0, 12);
    const q: Vec3 = [0.3, -7, 11];
    close(fromFrame(f, toFrame(f, q)), q);
    expect(sameAxes(f, planeFrame(v[0]!, v[1]!, v[2]!))).toBe(true);
    expect(sameAxes(f, planeFrame([0, 0, 0], [1, 0, 0], [0, 1, 0]))).toBe(false);
  });
});

describe("fitLayout", () => {
  const points: Vec3[] = [
    [-1, -1, 0],
    [2, 0, 0],
    [0, 1.5, 0],
    [0.2, 0.1, 1.5],
  ];
  const opts = { width: 700, height: 600, caption: 20, margin: 20 };

  it("fits every point in both drawings, one scale for both, face-on above the side view", () => {
    const L = fitLayout(points, opts);
    expect(fits(L, points, 19)).toBe(true);
    expect(L.side.top).toBeGreaterThan(L.face.top + L.face.height);
    expect(L.side.top + L.side.height).toBeLessThanOrEqual(opts.height + 1e-9);
    // The same s lands at the same pixel x in both drawings.
    for (const p of points) expect(facePx(L, p)[0]).toBe(sidePx(L, p)[0]);
    // t up in the face-on drawing, h up in the side view.
    expect(facePx(L, [0, 1, 0])[1]).toBeLessThan(facePx(L, [0, 0, 0])[1]);
    expect(sidePx(L, [0, 0, 1])[1]).toBeLessThan(sidePx(L, [0, 0, 0])[1]);
  });

  it("gives a side view some height even when everything lies in the plane", () => {
    const L = fitLayout(points.slice(0, 3), opts);
    expect(L.side.height).toBeGreaterThan(L.k * 0.5);
  });

  it("a far point no longer fits the old layout", () => {
    const L = fitLayout(points, opts);
    expect(fits(L, [...points, [50, 0, 0]], 0)).toBe(false);
  });
});

describe("draggedTo", () => {
  const f = planeFrame([0, 0, 0], [2, 0, 0], [0, 2, 0]);
  const L = fitLayout(
    [
      [-1, -1, 0],
      [1, 1, 1.5],
    ],
    { width: 400, height: 400, caption: 20, margin: 20 },
  );

  it("moves along a and b in the face-on drawing, keeping the height", () => {
    const p = draggedTo(f, L, "face", [0.5, 0.5, 1.5], 2 * L.k, -L.k);
    close(p, [2.5, 1.5, 1.5]);
  });

  it("moves along a and n̂ in the side view, keeping the place across", () => {
    const p = draggedTo(f, L, "side", [0.5, 0.5, 1.5], L.k, L.k);
    close(p, [1.5, 0.5, 0.5]);
  });
});

describe("fitLayout without the side view", () => {
  it("gives the face-on drawing all the height", () => {
    const points: Vec3[] = [
      [-1, -1, 0],
      [1, 1, 2],
    ];
    const both = fitLayout(points, { width: 300, height: 200, caption: 20, margin: 20 });
    const one = fitLayout(points, { width: 300, height: 200, caption: 20, margin: 20, side: false });
    expect(one.side.height).toBe(0);
    expect(one.face.height).toBeGreaterThan(both.face.height);
    expect(fits(one, points, 19)).toBe(true);
  });
});
