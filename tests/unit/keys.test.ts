import { describe, expect, it } from "vitest";
import { keyOffset, nudge } from "../../web/src/inputs/keys";

const key = (k: string, mods: { shiftKey?: boolean; altKey?: boolean } = {}) =>
  keyOffset({ key: k, shiftKey: false, altKey: false, ...mods });

describe("keyboard moves", () => {
  it("maps arrows to x and y, Alt+arrows to z, Shift to larger steps", () => {
    expect(key("ArrowRight")).toEqual([0.1, 0, 0]);
    expect(key("ArrowLeft", { shiftKey: true })).toEqual([-1, 0, 0]);
    expect(key("ArrowUp")).toEqual([0, 0.1, 0]);
    expect(key("ArrowDown", { altKey: true })).toEqual([0, 0, -0.1]);
    expect(key("ArrowUp", { altKey: true, shiftKey: true })).toEqual([0, 0, 1]);
    expect(key("a")).toBeNull();
    expect(key("PageDown")).toBeNull(); // left to step navigation
  });

  it("rounds float dust away", () => {
    expect(nudge(nudge([0.1, 0, 0], [0.1, 0, 0]), [0.1, 0, 0])).toEqual([0.3, 0, 0]);
  });
});
