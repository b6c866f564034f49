import { describe, expect, it } from "vitest";
import { parseHash, toHash } from "../../web/src/state/hash";
import { DEFAULT_SCENE, type Scene } from "../../web/src/state/scene";
import { CASES } from "../../web/src/cases/cases";

const scene: Scene = { v1: [1, 2, 3], v2: [-1.5, 0, 2.5e-3], v3: [0, 0, 1e21], P: [0.1, 0.2, 0.3], r: [0, 0, -1] };

describe("parseHash", () => {
  it("reads every handle, in any form Number() reads", () => {
    const parsed = parseHash("#v1=1,2,3&v2=-1.5,0,2.5e-3&v3=0,0x0,1e21&P=.1,0.2,0.3&r=0,0,-1");
    expect(parsed.scene).toEqual(scene);
    expect(parsed.problems).toEqual([]);
  });

  it("round-trips through toHash exactly", () => {
    const awkward: Scene = { ...scene, P: [0.1 + 0.2, -1 / 3, 5e-324] };
    expect(parseHash(toHash(awkward)).scene).toEqual(awkward);
  });

  it("reads a hand-typed exponent with + and percent-escapes", () => {
    expect(parseHash("#P=2.5e+3,1e%2B2,%2D1").scene.P).toEqual([2500, 100, -1]);
    expect(parseHash("#P=1%,0,0").problems[0]).toContain("“1%” is not a finite number");
  });

  it("uses the defaults for missing values, without complaint", () => {
    expect(parseHash("")).toMatchObject({ scene: DEFAULT_SCENE, problems: [] });
    expect(parseHash("#P=1,1,1").scene).toEqual({ ...DEFAULT_SCENE, P: [1, 1, 1] });
  });

  it.each([
    ["v1=1,2", "v1 needs 3 numbers separated by commas, got 2"],
    ["v2=1,2,3,4", "v2 needs 3 numbers separated by commas, got 4"],
    ["v3=1,NaN,3", "v3 “NaN” is not a finite number"],
    ["P=Infinity,0,0", "P “Infinity” is not a finite number"],
    ["P=1e400,0,0", "P “1e400” is not a finite number"],
    ["r=1,,3", "r “” is not a finite number"],
    ["r=", "r needs 3 numbers separated by commas, got 1"],
    ["v1=<b>x</b>,0,0", "v1 “<b>x</b>” is not a finite number"],
    ["r=0,0,0", "r = (0, 0, 0) is no direction"],
  ])("replaces %s by the default and says why", (hash, message) => {
    const parsed = parseHash(`#${hash}`);
    expect(parsed.scene).toEqual(DEFAULT_SCENE);
    expect(parsed.problems).toHaveLength(1);
    expect(parsed.problems[0]).toContain(message);
    expect(parsed.problems[0]).toContain("using the default");
  });

  it("keeps the good values when one is bad", () => {
    const parsed = parseHash("#v1=9,9,9&v2=oops");
    expect(parsed.scene.v1).toEqual([9, 9, 9]);
    expect(parsed.scene.v2).toEqual(DEFAULT_SCENE.v2);
  });

  it("shortens very long bad values in the notice", () => {
    const parsed = parseHash(`#P=${"9".repeat(5000)}x,0,0`);
    expect(parsed.problems[0]!.length).toBeLessThan(200);
  });

  it("names keys it does not own and leaves them out of the links it writes", () => {
    const parsed = parseHash(`#P=1,1,1&future=x%26y&step=3&mode=distance&${"j".repeat(100)}=1`);
    expect(parsed.unknownKeys).toEqual(["future", "j".repeat(100)]);
    expect(parsed.problems.at(-1)).toMatch(/“future”, “j+…” are not a key of this lab's links; dropped\./);
    expect(toHash(parsed.scene, parsed.settings)).toMatch(/&mode=distance&step=3$/);
  });
});

describe("preset=name in the link", () => {
  it("alone opens that case's scene and mode", () => {
    const edge = CASES.find((c) => c.name === "edge-hit")!;
    const parsed = parseHash("#preset=edge-hit");
    expect(parsed.problems).toEqual([]);
    expect(parsed.scene).toEqual(edge.scene);
    expect(parsed.settings).toMatchObject({ preset: "edge-hit", mode: edge.mode });
    const dist = CASES.find((c) => c.mode === "distance")!;
    expect(parseHash(`#preset=${dist.name}`).settings.mode).toBe("distance");
    // The link's own handles still win.
    expect(parseHash("#preset=edge-hit&P=9,9,9").scene).toEqual({ ...edge.scene, P: [9, 9, 9] });
  });

  it("says so when no case has that name, and shows the default scene", () => {
    const parsed = parseHash("#preset=no-such-case");
    expect(parsed.problems).toEqual(["There is no case named “no-such-case”; showing the default scene."]);
    expect(parsed.scene).toEqual(DEFAULT_SCENE);
    expect(parsed.settings.preset).toBeNull();
  });
});
