import { describe, expect, it } from "vitest";
import { parseInbound, resultMessage } from "../../web/src/embed/messages";
import { mergeQueryIntoHash } from "../../web/src/embed/params";
import { panelCss, shownPanels } from "../../web/src/embed/panels";
import { parseHash } from "../../web/src/state/hash";
import { DEFAULT_SETTINGS } from "../../web/src/state/settings";
import { isLocked } from "../../web/src/state/lock";
import { answerWith } from "./fixtures";

describe("postMessage inbound messages", () => {
  it("accepts raytri:get and a partial raytri:set", () => {
    expect(parseInbound({ type: "raytri:get" })).toEqual({ message: { type: "raytri:get" } });
    expect(parseInbound({ type: "raytri:set", scene: { P: [0, 0, 1] } })).toEqual({
      message: { type: "raytri:set", scene: { P: [0, 0, 1] } },
    });
    expect(parseInbound({ type: "raytri:set", scene: { v1: [1, 2, 3], r: [0, 0, -1] } })).toMatchObject({
      message: { scene: { v1: [1, 2, 3], r: [0, 0, -1] } },
    });
  });

  it("leaves other scripts' messages alone", () => {
    for (const data of [null, undefined, 42, "raytri:set", [1], { type: "other:set" }, { type: 3 }, {}])
      expect(parseInbound(data)).toEqual({ ignored: "not ours" });
  });

  it("refuses malformed raytri: messages with a reason, never throwing", () => {
    const bad = [
      { type: "raytri:eval", code: "alert(1)" },
      { type: "raytri:set" },
      { type: "raytri:set", scene: [] },
      { type: "raytri:set", scene: {} },
      { type: "raytri:set", scene: { Q: [0, 0, 0] } },
      { type: "raytri:set", scene: { P: [0, 0] } },
      { type: "raytri:set", scene: { P: [0, 0, "1"] } },
      { type: "raytri:set", scene: { P: [0, 0, Infinity] } },
      { type: "raytri:set", scene: { P: [0, 0, NaN] } },
      { type: "raytri:set", scene: { r: [0, 0, 0] } },
      { type: "raytri:set", scene: { P: [0, 0, 1], v9: [1, 1, 1] } },
    ];
    for (const data of bad) expect(parseInbound(data)).toMatchObject({ ignored: "bad" });
  });

  it("copies the vectors it accepts (no reference to the sender's arrays)", () => {
    const P = [1, 2, 3];
    const parsed = parseInbound({ type: "raytri:set", scene: { P } });
    P[0] = 99;
    expect(parsed).toMatchObject({ message: { scene: { P: [1, 2, 3] } } });
  });

  it("builds raytri:result from Python's answer", () => {
    const result = answerWith();
    expect(resultMessage(result)).toEqual({
      type: "raytri:result",
      scene: result.scene,
      result: result.ok ? result.intersect : null,
      closest: result.ok ? result.closest : null,
      solver: "shipped",
    });
    expect(resultMessage({ ok: false, error: "boom", scene: result.scene, ms: 1 })).toEqual({
      type: "raytri:result",
      scene: result.scene,
      result: null,
      closest: null,
      error: "boom",
      solver: "shipped",
    });
    expect(resultMessage({ ...result, solver: "edited" })).toMatchObject({ solver: "edited" });
  });
});

describe("query parameters", () => {
  it("adds ?embed=1 and other known keys to the hash; the hash wins", () => {
    expect(mergeQueryIntoHash("?embed=1", "")).toBe("#embed=1");
    expect(mergeQueryIntoHash("?embed=1&lock=v1,v2", "#P=1,2,3")).toBe("#P=1,2,3&embed=1&lock=v1,v2");
    expect(mergeQueryIntoHash("?P=9,9,9", "#P=1,2,3")).toBe("#P=1,2,3");
    expect(mergeQueryIntoHash("?utm_source=lms", "#P=1,2,3")).toBe("#P=1,2,3");
    const { settings } = parseHash(mergeQueryIntoHash("?embed=1&lock=v1,v2,v3", ""));
    expect(settings.embed).toBe(true);
    expect(settings.lock).toEqual(["v1", "v2", "v3"]);
  });
});

describe("panels and locks", () => {
  it("shows every panel by default, the results in embed mode, or the named ones", () => {
    expect(shownPanels(DEFAULT_SETTINGS)).toBeNull();
    expect(shownPanels({ embed: true, panels: null })).toEqual(["verdict", "solution"]);
    expect(shownPanels({ embed: true, panels: ["equation"] })).toEqual(["equation"]);
    expect(panelCss(null)).toBe("");
    expect(panelCss(["verdict", "solution"])).toBe(
      '[data-panel]:not([data-panel="verdict"]):not([data-panel="solution"]){display:none!important}',
    );
    // a name that is not a plain word never reaches the stylesheet
    expect(panelCss(['x"]{}*{color:red'])).toBe("[data-panel]{display:none!important}");
  });

  it("locks only the named handles", () => {
    expect(isLocked({ lock: ["v1", "v2", "v3"] }, "v2")).toBe(true);
    expect(isLocked({ lock: ["v1", "v2", "v3"] }, "P")).toBe(false);
    expect(isLocked(DEFAULT_SETTINGS, "v1")).toBe(false);
  });
});
