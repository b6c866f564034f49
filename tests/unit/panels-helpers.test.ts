import { afterEach, describe, expect, it, vi } from "vitest";
import { createApp } from "../../web/src/state/actions";
import { DEFAULT_SETTINGS } from "../../web/src/state/settings";
import { DEFAULT_SCENE } from "../../web/src/state/scene";
import { hookJson, hookNumber } from "../../web/src/panels/hooks";
import { engineView } from "../../web/src/panels/engine-text";
import { mathSegments } from "../../web/src/ui/dom";
import { createGate } from "../../web/src/panels/gate";
import { showNumber, showVec } from "../../web/src/panels/text";

describe("test hooks", () => {
  it("give Python's full-precision values, or empty", () => {
    expect(hookNumber(0.1 + 0.2)).toBe("0.30000000000000004");
    expect(hookNumber(-1.5e-20)).toBe("-1.5e-20");
    expect(hookNumber(null)).toBe("");
    expect(hookNumber(undefined)).toBe("");
    expect(hookJson([1 / 3, 0, -2])).toBe("[0.3333333333333333,0,-2]");
    expect(hookJson([[1, 2, 3]])).toBe("[[1,2,3]]");
    expect(hookJson(null)).toBe("");
  });
});

describe("engineView", () => {
  it("shows the stage and the percentage while loading", () => {
    expect(engineView({ state: "loading", stage: "Loading Python (Pyodide)…", progress: 0.4 })).toEqual({
      state: "loading",
      text: "Loading Python (Pyodide)…",
      percent: "40%",
      progress: 0.4,
    });
    expect(engineView({ state: "loading", stage: "x", progress: 7 }).progress).toBe(1);
  });
  it("shows versions and start-up time when ready", () => {
    expect(engineView({ state: "ready", versions: { numpy: "2.4.3" }, startMs: 1890, fromSnapshot: false }).text).toBe(
      "Python ready · numpy 2.4.3 · 1.9 s",
    );
    expect(
      engineView({ state: "ready", versions: { python: "3.13.2", numpy: "2.4.3" }, startMs: 950, fromSnapshot: true })
        .text,
    ).toBe("Python 3.13.2 ready · numpy 2.4.3 · 0.95 s");
  });
  it("shows the error", () => {
    expect(engineView({ state: "error", message: "404" })).toMatchObject({
      state: "error",
      text: "Python failed to load: 404",
    });
  });
});

describe("plain-text numbers and symbols", () => {
  it("use a true minus sign", () => {
    expect(showNumber(-0.25)).toBe("−0.25");
    expect(showNumber(-1e-17)).toBe("−1e−17");
    expect(showNumber(null)).toBe("—");
    expect(showVec([1, -2, 0])).toBe("(1, −2, 0)");
  });
  it("find the lecture's symbols in a sentence", () => {
    expect(mathSegments("on edge e23 (u + v = 1)")).toEqual([
      { text: "on edge " },
      { symbol: "e", sub: "23" },
      { text: " (" },
      { symbol: "u" },
      { text: " + " },
      { symbol: "v" },
      { text: " = 1)" },
    ]);
    expect(mathSegments("at α = 2, value")).toEqual([{ text: "at " }, { symbol: "α" }, { text: " = 2, value" }]);
  });
});

describe("createGate", () => {
  afterEach(() => vi.useRealTimers());

  it("renders at once, or at most once per interval while dragging, and flushes on release", () => {
    vi.useFakeTimers();
    const { store, actions } = createApp({ scene: DEFAULT_SCENE, settings: DEFAULT_SETTINGS, problems: [] });
    const render = vi.fn();
    const gate = createGate(store, render, 50);
    gate.request();
    expect(render).toHaveBeenCalledTimes(1);

    actions.startDrag("v1");
    gate.request(); // too soon after the last render: waits
    gate.request();
    expect(render).toHaveBeenCalledTimes(1);
    vi.advanceTimersByTime(60);
    expect(render).toHaveBeenCalledTimes(2);

    gate.request();
    expect(render).toHaveBeenCalledTimes(2);
    actions.endDrag(); // letting go renders the pending answer immediately
    expect(render).toHaveBeenCalledTimes(3);
    vi.advanceTimersByTime(100);
    expect(render).toHaveBeenCalledTimes(3);
    gate.dispose();
  });
});
