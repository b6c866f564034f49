import { describe, expect, it } from "vitest";
import { parseHash, toHash } from "../../web/src/state/hash";
import { DEFAULT_SCENE } from "../../web/src/state/scene";
import {
  DEFAULT_SETTINGS,
  lessonKeysEnabled,
  NO_PARENT,
  parseSettings,
  settingsToParams,
  type Settings,
} from "../../web/src/state/settings";

const parse = (hash: string) => parseHash(hash);

describe("settings in the hash", () => {
  it("defaults when absent", () => {
    expect(parse("#P=1,2,3").settings).toEqual(DEFAULT_SETTINGS);
    expect(toHash(DEFAULT_SCENE)).not.toMatch(/mode|step|present/);
  });

  it("reads every setting", () => {
    const { settings, problems } = parse(
      "#mode=distance&step=4&present=1&everything=1&embed=true&lock=v1,v2,v3&origin=https://lms.example.edu/course/1" +
        "&panels=verdict,solution&preset=vertex-hit&rays=5000&cone=30&theme=dark",
    );
    expect(problems).toEqual([]);
    expect(settings).toEqual({
      mode: "distance",
      step: 3, // step=4 in the link is "Step 4 of 14", index 3
      present: true,
      everything: true,
      embed: true,
      lock: ["v1", "v2", "v3"],
      origin: "https://lms.example.edu",
      panels: ["verdict", "solution"],
      preset: "vertex-hit",
      rays: 5000,
      cone: 30,
      theme: "dark",
      mesh: "cube",
      scorm: false,
      questions: null,
      pass: 0.8,
      cases: null,
    } satisfies Settings);
  });

  it("reads mesh= for solid mode and writes it only when it is not the cube", () => {
    for (const mesh of ["bunny", "torus", "lprism", "file"] as const) {
      const settings: Settings = { ...DEFAULT_SETTINGS, mode: "solid", mesh };
      const hash = toHash(DEFAULT_SCENE, settings);
      expect(hash).toMatch(new RegExp(`&mode=solid&mesh=${mesh}$`));
      expect(parse(hash).settings).toEqual(settings);
    }
    expect(toHash(DEFAULT_SCENE, { ...DEFAULT_SETTINGS, mode: "solid" })).not.toMatch(/mesh=/);
    expect(parse("#mode=solid").settings.mesh).toBe("cube");
  });

  it("round-trips through the hash, writing only what differs from the defaults", () => {
    const settings: Settings = { ...DEFAULT_SETTINGS, mode: "fan", step: 0, lock: ["P"], rays: 100000, cone: 12 };
    const hash = toHash(DEFAULT_SCENE, settings);
    expect(hash).toMatch(/&mode=fan&step=1&lock=P&rays=100000&cone=12$/); // the first step, as shown
    expect(parse(hash).settings).toEqual(settings);
  });

  it.each([
    ["mode=walk", "mode “walk” is not one of ray, distance, fan, solid; ignored."],
    ["step=0", "step “0” is not a whole number from 1 to 100; ignored."],
    ["cone=90", "cone “90” is not a whole number from 1 to 85; ignored."],
    ["step=-1", "step “-1” is not a whole number from 1 to 100; ignored."],
    ["step=2.5", "step “2.5” is not a whole number"],
    ["present=yes", "present “yes” is not 1 or 0"],
    ["lock=v1,Q", "lock “v1,Q” is not a list of v1, v2, v3, P, r"],
    ["preset=<script>", "preset “<script>” is not a case name"],
    ["rays=1e9", "rays “1e9” is not a whole number from 1 to 100000"],
    ["theme=blue", "theme “blue” is not one of light, dark"],
    ["mesh=teapot", "mesh “teapot” is not one of cube, bunny, torus, lprism, file"],
  ])("refuses %s with a notice and keeps the default", (param, message) => {
    const { settings, problems } = parseSettings(new Map([param.split("=") as [string, string]]));
    expect(settings).toEqual(DEFAULT_SETTINGS);
    expect(problems).toHaveLength(1);
    expect(problems[0]).toContain(message);
  });

  it.each(["origin=javascript:alert(1)", "origin=nope", "origin=localhost:8794", "origin=ftp://x.org"])(
    "fails closed on %s: no parent is heard, and a notice says so",
    (param) => {
      const { settings, problems } = parseSettings(new Map([param.split(/=(.*)/s).slice(0, 2) as [string, string]]));
      expect(settings).toEqual({ ...DEFAULT_SETTINGS, origin: NO_PARENT });
      expect(problems).toHaveLength(1);
      expect(problems[0]).toMatch(
        /is not an origin such as https:\/\/lms\.example\.edu; no embedding page will be heard/,
      );
    },
  );

  it("shows the default panels with a notice when panels= names none of them", () => {
    expect(parseSettings(new Map([["panels", "bogus,,x"]]))).toMatchObject({
      settings: { panels: null },
      problems: [expect.stringMatching(/^panels “bogus,,x” names no panel/)],
    });
    expect(parseSettings(new Map([["panels", "verdict,nope"]])).settings.panels).toBeNull();
    expect(parseSettings(new Map([["panels", "verdict,equation"]])).settings.panels).toEqual(["verdict", "equation"]);
  });

  it("keeps lesson keys to embedded pages that show the lesson", () => {
    expect(lessonKeysEnabled(DEFAULT_SETTINGS)).toBe(true);
    expect(lessonKeysEnabled({ embed: true, panels: null })).toBe(false);
    expect(lessonKeysEnabled({ embed: true, panels: ["verdict", "tabs"] })).toBe(true);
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
