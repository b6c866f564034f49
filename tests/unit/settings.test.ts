import { describe, expect, it } from "vitest";
import { parseHash, toHash } from "../../web/src/state/hash";
import { DEFAULT_SCENE } from "../../web/src/state/scene";
import { DEFAULT_SETTINGS, parseSettings, settingsToParams, type Settings } from "../../web/src/state/settings";

const parse = (hash: string) => parseHash(hash);

describe("settings in the hash", () => {
  it("defaults when absent", () => {
    expect(parse("#P=1,2,3").settings).toEqual(DEFAULT_SETTINGS);
    expect(toHash(DEFAULT_SCENE)).not.toMatch(/mode|step|present/);
  });

  it("reads every setting", () => {
    const { settings, problems } = parse(
      "#mode=distance&step=4&present=1&embed=true&lock=v1,v2,v3&origin=https://lms.example.edu/course/1" +
        "&panels=verdict,solution&preset=vertex-hit&rays=5000&theme=dark",
    );
    expect(problems).toEqual([]);
    expect(settings).toEqual({
      mode: "distance",
      step: 4,
      present: true,
      embed: true,
      lock: ["v1", "v2", "v3"],
      origin: "https://lms.example.edu",
      panels: ["verdict", "solution"],
      preset: "vertex-hit",
      rays: 5000,
      theme: "dark",
    } satisfies Settings);
  });

  it("round-trips through the hash, writing only what differs from the defaults", () => {
    const settings: Settings = { ...DEFAULT_SETTINGS, mode: "fan", step: 0, lock: ["P"], rays: 100000 };
    const hash = toHash(DEFAULT_SCENE, settings);
    expect(hash).toMatch(/&mode=fan&step=0&lock=P&rays=100000$/);
    expect(parse(hash).settings).toEqual(settings);
  });

  it.each([
    ["mode=walk", "mode “walk” is not one of ray, distance, fan; ignored."],
    ["step=-1", "step “-1” is not a whole number from 0 to 99; ignored."],
    ["step=2.5", "step “2.5” is not a whole number"],
    ["present=yes", "present “yes” is not 1 or 0"],
    ["lock=v1,Q", "lock “v1,Q” is not a list of v1, v2, v3, P, r"],
    ["origin=javascript:alert(1)", "origin “javascript:alert(1)” is not an http(s) origin"],
    ["origin=nope", "origin “nope” is not an origin such as"],
    ["preset=<script>", "preset “<script>” is not a case name"],
    ["rays=1e9", "rays “1e9” is not a whole number from 1 to 100000"],
    ["theme=blue", "theme “blue” is not one of light, dark"],
  ])("refuses %s with a notice and keeps the default", (param, message) => {
    const { settings, problems } = parseSettings(new Map([param.split("=") as [string, string]]));
    expect(settings).toEqual(DEFAULT_SETTINGS);
    expect(problems).toHaveLength(1);
    expect(problems[0]).toContain(message);
  });

  it("a bad setting does not spoil a good scene", () => {
    const parsed = parse("#P=1,2,3&mode=nope");
    expect(parsed.scene.P).toEqual([1, 2, 3]);
    expect(parsed.problems).toHaveLength(1);
  });

  it("writes no parameter for defaults", () => {
    expect(settingsToParams(DEFAULT_SETTINGS)).toEqual([]);
  });
});
