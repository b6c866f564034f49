import { describe, expect, it } from "vitest";
import { DEFAULT_SCENE } from "../../web/src/state/scene";
import {
  frameBox,
  boundingSphere,
  closestOnLineToRay,
  cross,
  fitDistance,
  normalDisplayLength,
  draggedValue,
  snapStep,
  worldPerPixel,
} from "../../web/src/view/math";

describe("closestOnLineToRay", () => {
  it("finds the axis parameter nearest a skew ray", () => {
    // x axis through (0,0,0); a ray going down through (3, 5, 10)
    expect(closestOnLineToRay([0, 0, 0], [1, 0, 0], [3, 5, 10], [0, 0, -1])).toBeCloseTo(3);
    // the line through (1,2,3) along y, a ray parallel to x through (7, -4, 3)
    expect(closestOnLineToRay([1, 2, 3], [0, 1, 0], [7, -4, 3], [1, 0, 0])).toBeCloseTo(-6);
  });
  it("is null for parallel directions", () => {
    expect(closestOnLineToRay([0, 0, 0], [0, 0, 1], [1, 1, 5], [0, 0, -2])).toBeNull();
    expect(closestOnLineToRay([0, 0, 0], [0, 0, 0], [1, 1, 5], [0, 0, -2])).toBeNull();
  });
});

describe("screen scale and framing", () => {
  it("worldPerPixel spans the view height at the given distance", () => {
    // fov 90°: the view is 2·d tall
    expect(worldPerPixel(5, 90, 500) * 500).toBeCloseTo(10);
  });
  it("fitDistance uses the narrower field of view", () => {
    const wide = fitDistance(1, 40, 2, 1);
    const tall = fitDistance(1, 40, 0.5, 1);
    expect(wide).toBeCloseTo(1 / Math.sin((20 * Math.PI) / 180));
    expect(tall).toBeGreaterThan(wide);
  });
  it("boundingSphere holds every point", () => {
    const points = [DEFAULT_SCENE.v1, DEFAULT_SCENE.v2, DEFAULT_SCENE.v3, DEFAULT_SCENE.P];
    const { center, radius } = boundingSphere(points);
    for (const p of points)
      expect(Math.hypot(p[0] - center[0], p[1] - center[1], p[2] - center[2])).toBeLessThanOrEqual(radius + 1e-12);
  });
});

describe("normal for display", () => {
  it("is e12 × e13 with a readable length", () => {
    expect(cross([2, 0, 0], [0, 2, 0])).toEqual([0, 0, 4]);
    expect(normalDisplayLength([0, 0, 4], [2, 0, 0], [0, 2, 0])).toBeCloseTo(1);
  });
  it("is hidden (length 0) for a degenerate triangle", () => {
    expect(normalDisplayLength([0, 0, 0], [2, 0, 0], [4, 0, 0])).toBe(0);
  });
});

describe("snapping a drag", () => {
  it("rounds to a decade below a pixel, at any scale", () => {
    expect(snapStep(0.0047)).toBe(0.001);
    expect(snapStep(0.05)).toBe(0.01);
    expect(snapStep(3e-13)).toBeCloseTo(1e-13, 25);
    expect(snapStep(Number.NaN)).toBe(0.001);
  });
  it("rounds the moved value and keeps unchanged coordinates exact", () => {
    const scene = { ...DEFAULT_SCENE, v1: [0.12345, 0, 0] as const };
    expect(draggedValue(scene, "v1", [0.12345, 0.40004, -0.2], 0.001)).toEqual([0.12345, 0.4, -0.2]);
  });
  it("moving the tip gives the direction r, rounded, not the tip", () => {
    expect(draggedValue(DEFAULT_SCENE, "r", [0.7, 0.6, 0.5], 0.001)).toEqual([0.2, 0.1, -1]);
    expect(draggedValue(DEFAULT_SCENE, "r", [0.5001, 0.5, 1.5], 0.001)).toEqual([0, 0, 0]); // refused by the actions
  });
});

describe("frameBox", () => {
  it("leaves the bottom band out and raises the centre by half of it", () => {
    const box = frameBox(800, 40, 20, 60);
    expect(box.safeHeight).toBe(720);
    expect(box.raise).toBe(20);
    expect(box.fovDeg).toBeLessThan(40);
    expect(Math.tan((box.fovDeg * Math.PI) / 360) / Math.tan((40 * Math.PI) / 360)).toBeCloseTo(720 / 800, 12);
  });
});
