import { describe, expect, it } from "vitest";
import { keyMove, nudge } from "../../web/src/inputs/keys";
import { addStep, dragGrain, keyStep, snapMoved, snapToStep } from "../../web/src/state/precision";
import { DEFAULT_SCENE, type Scene, type Vec3 } from "../../web/src/state/scene";

const key = (k: string, mods: { shiftKey?: boolean; altKey?: boolean } = {}) => ({
  key: k,
  shiftKey: false,
  altKey: false,
  ...mods,
});
const scaled = (f: number): Scene =>
  Object.fromEntries(Object.entries(DEFAULT_SCENE).map(([k, v]) => [k, v.map((x) => x * f)])) as unknown as Scene;

describe("keyboard moves", () => {
  it("maps arrows to x and y, Alt+arrows to z", () => {
    expect(keyMove(key("ArrowRight"))).toEqual({ axis: 0, sign: 1 });
    expect(keyMove(key("ArrowUp"))).toEqual({ axis: 1, sign: 1 });
    expect(keyMove(key("ArrowDown", { altKey: true }))).toEqual({ axis: 2, sign: -1 });
    expect(keyMove(key("a"))).toBeNull();
    expect(keyMove(key("PageDown"))).toBeNull(); // left to step navigation
  });

  it("steps 0.1 (Shift: 1) in the default scene and rounds float dust away", () => {
    const once = nudge(DEFAULT_SCENE, [0.1, 0, 0], key("ArrowRight")) as Vec3;
    expect(nudge(DEFAULT_SCENE, once, key("ArrowRight"))).toEqual([0.3, 0, 0]);
    expect(nudge(DEFAULT_SCENE, [0, 0, 0], key("ArrowLeft", { shiftKey: true }))).toEqual([-1, 0, 0]);
  });

  it("scales the step with the scene and never touches the other coordinates", () => {
    const tiny = scaled(1e-6); // the default scene, 2e-6 across
    expect(keyStep(tiny, false)).toBeCloseTo(1e-7, 20);
    expect(nudge(tiny, [0.5e-6, 1e-12, 1.5e-6], key("ArrowRight"))).toEqual([0.6e-6, 1e-12, 1.5e-6]);
    expect(nudge(DEFAULT_SCENE, [0.5, 1e-12, 1.5], key("ArrowRight"))).toEqual([0.6, 1e-12, 1.5]);
  });

  it("says when a step cannot change a coordinate, and works near the largest coordinates", () => {
    expect(nudge(DEFAULT_SCENE, [1e20, 0, 0], key("ArrowRight"))).toMatch(/cannot change x = 100000000000000000000/);
    const huge = scaled(1e299);
    expect(nudge(huge, [5e298, 0, 0], key("ArrowRight"))).toEqual([6e298, 0, 0]);
    expect(addStep(1, 1e-15)).toBe(1 + 1e-15);
  });
});

describe("drag rounding", () => {
  it("rounds to a thousandth of the scene's size, at any size", () => {
    expect(dragGrain(DEFAULT_SCENE)).toBe(1e-3);
    expect(snapToStep(0.123456, 1e-3)).toBe(0.123);
    expect(snapToStep(1.23456e-6, 1e-9)).toBe(1.235e-6);
    const tiny = scaled(1e-6);
    // A 1-pixel drag in a 2e-6 scene moves P, it does not snap it to (0, 0, 0).
    expect(snapMoved(tiny.P, [0.5004e-6, 0.5e-6, 1.5e-6], dragGrain(tiny))).toEqual([5e-7, 5e-7, 1.5e-6]);
    expect(snapMoved([0.5, 1e-12, 1.5], [0.51234, 1e-12, 1.5], 1e-3)).toEqual([0.512, 1e-12, 1.5]);
  });
});
