// The actions: one rule for every scene that arrives, locks enforced by source, step → mode.
import { describe, expect, it } from "vitest";
import { CASES } from "../../web/src/cases/cases";
import { parseInbound } from "../../web/src/embed/messages";
import { STEPS } from "../../web/src/lesson/steps";
import { createApp } from "../../web/src/state/actions";
import { parseHash } from "../../web/src/state/hash";
import { DEFAULT_SCENE, sameScene, type HandleName, type Scene } from "../../web/src/state/scene";
import { DEFAULT_SETTINGS, type Settings } from "../../web/src/state/settings";
import { STEP_MODES } from "../../web/src/state/steps";
import { toHash } from "../../web/src/state/hash";
import { answerWith } from "./fixtures";

const app = (settings: Partial<Settings> = {}, scene: Scene = DEFAULT_SCENE) =>
  createApp({ scene, settings: { ...DEFAULT_SETTINGS, ...settings }, problems: [] });
const ALL: HandleName[] = ["v1", "v2", "v3", "P", "r"];

// Holes, non-numbers, wrong lengths, non-finite and out-of-range values, the zero direction.
// eslint-disable-next-line no-sparse-arrays
const BAD_VALUES: unknown[] = [
  [0.5, , 1.5],
  [1, 2],
  [1, 2, 3, 4],
  [1, "2", 3],
  [NaN, 0, 0],
  [0, Infinity, 0],
  [1e301, 0, 0],
  null,
  "1,2,3",
  { 0: 1, 1: 2, 2: 3, length: 3 },
];

describe("every way a scene arrives refuses the same bad values", () => {
  it.each(BAD_VALUES.map((v, i) => [i, v]))("bad value #%i", (_i, value) => {
    // the embedding page
    expect(parseInbound({ type: "raytri:set", scene: { P: value } })).toMatchObject({ ignored: "bad" });
    // typed, dragged, keyed (setHandle), and a whole scene (a case, the exercise)
    const a = app();
    expect(a.actions.setHandle("P", value).ok).toBe(false);
    expect(a.actions.setScene({ ...DEFAULT_SCENE, P: value }).ok).toBe(false);
    expect(a.actions.openCase({ ...CASES[0]!, scene: { ...DEFAULT_SCENE, P: value } as unknown as Scene }).ok).toBe(
      false,
    );
    expect(a.store.scene.value).toEqual(DEFAULT_SCENE);
    expect(a.store.notices.value.length).toBeGreaterThan(0);
  });

  it("a link (text) refuses holes, words and wrong lengths with the same rule", () => {
    for (const text of ["0.5,,1.5", "1,2", "1,2,3,4", "1,x,3", "NaN,0,0", "0,Infinity,0", "1e301,0,0"]) {
      const parsed = parseHash(`#P=${text}`);
      expect(parsed.scene.P).toEqual(DEFAULT_SCENE.P);
      expect(parsed.problems[0]).toMatch(/^P /);
    }
    expect(parseHash("#r=0,0,0").problems[0]).toMatch(/r = \(0, 0, 0\) is no direction/);
  });

  it("r = (0, 0, 0) is refused everywhere", () => {
    const a = app();
    expect(a.actions.setHandle("r", [0, 0, 0]).ok).toBe(false);
    expect(parseInbound({ type: "raytri:set", scene: { r: [0, 0, 0] } })).toMatchObject({ ignored: "bad" });
  });

  it("stores −0 as 0", () => {
    const a = app();
    a.actions.setHandle("P", [-0, 1, 2]);
    expect(Object.is(a.store.scene.value.P[0], 0)).toBe(true);
  });
});

describe("locks", () => {
  it("refuse every user path and say why", () => {
    const a = app({ lock: ALL });
    const outcomes = [
      a.actions.setHandle("P", [1, 1, 1]),
      a.actions.setScene({ v1: [1, 0, 0] }),
      a.actions.swapV2V3(),
      a.actions.openCase(CASES.find((c) => !sameScene(c.scene, DEFAULT_SCENE))!),
      a.actions.dealExercise({ ...DEFAULT_SCENE, P: [0.2, 0.2, 2] }),
      a.actions.startDrag("v2"),
    ];
    for (const o of outcomes)
      expect(o).toMatchObject({ ok: false, reason: expect.stringMatching(/fixed by this page/) });
    expect(a.store.scene.value).toEqual(DEFAULT_SCENE);
    expect(a.store.dragging.value).toBeNull();
    expect(a.store.notices.value.join(" ")).toMatch(/fixed by this page/);
  });

  it("a locked handle that does not change is no refusal; an unlocked one still moves", () => {
    const a = app({ lock: ["P"] });
    expect(a.actions.setScene({ P: DEFAULT_SCENE.P, v1: [0, 0, 1] }).ok).toBe(true);
    expect(a.store.scene.value.v1).toEqual([0, 0, 1]);
    expect(a.actions.setHandle("P", [1, 2, 3]).ok).toBe(false);
  });

  it("a pasted link keeps the locked handles and the lock itself", () => {
    const a = app({ lock: ["P"], embed: true });
    a.actions.applyLink(parseHash("#P=9,9,9&v1=1,1,0&lock=&embed=0&mode=distance"));
    expect(a.store.scene.value.P).toEqual(DEFAULT_SCENE.P);
    expect(a.store.scene.value.v1).toEqual([1, 1, 0]);
    expect(a.store.settings.value).toMatchObject({ lock: ["P"], embed: true, mode: "distance" });
    expect(a.store.notices.value.join(" ")).toMatch(/P is fixed by this page/);
  });

  it("the embedding page may move locked handles", () => {
    const a = app({ lock: ALL });
    expect(a.actions.setScene({ P: [1, 1, 1] }, "page").ok).toBe(true);
    expect(a.store.scene.value.P).toEqual([1, 1, 1]);
  });
});

describe("the walkthrough's step brings its mode", () => {
  it("STEP_MODES matches the steps", () => {
    expect(STEPS.map((s) => s.mode)).toEqual(STEP_MODES);
  });

  it("goToStep opens the step with its mode, except in fan mode; a link's step does too", () => {
    const a = app();
    a.actions.goToStep(STEP_MODES.indexOf("distance"));
    expect(a.store.settings.value).toMatchObject({ mode: "distance" });
    a.actions.goToStep(-5);
    expect(a.store.settings.value).toMatchObject({ step: 0, mode: "ray" });
    a.actions.setMode("fan");
    a.actions.goToStep(99);
    expect(a.store.settings.value).toMatchObject({ step: STEP_MODES.length - 1, mode: "fan" });
    a.actions.closeWalkthrough();
    expect(a.store.settings.value.step).toBeNull();
    expect(app({ step: 12 }).store.settings.value.mode).toBe("distance");
  });

  it("showEverything sets the setting the link keeps; the step stays", () => {
    const a = app({ step: 0 });
    a.actions.showEverything(true);
    expect(a.store.settings.value).toMatchObject({ everything: true, step: 0 });
    expect(toHash(a.store.scene.value, a.store.settings.value)).toMatch(/&everything=1(&|$)/);
    a.actions.showEverything(false);
    expect(a.store.settings.value.everything).toBe(false);
  });
});

describe("drags", () => {
  it("Escape puts the handle back where the drag began", () => {
    const a = app();
    a.actions.startDrag("v2");
    a.actions.setHandle("v2", [3, 0, 0]);
    a.actions.setHandle("v2", [4, 0, 0]);
    expect(a.store.dragging.value).toBe("v2");
    a.actions.cancelDrag();
    expect(a.store.scene.value.v2).toEqual(DEFAULT_SCENE.v2);
    expect(a.store.dragging.value).toBeNull();
  });

  it("notices are said once each, and dismissed", () => {
    const a = app({ lock: ["P"] });
    for (let i = 0; i < 5; i++) a.actions.startDrag("P");
    expect(a.store.notices.value).toHaveLength(1);
    a.actions.dismissNotices();
    expect(a.store.notices.value).toEqual([]);
  });

  it("the ray count is checked", () => {
    const a = app();
    expect(a.actions.setRays(0).ok).toBe(false);
    expect(a.actions.setRays(2.5).ok).toBe(false);
    expect(a.actions.setRays(500).ok).toBe(true);
    expect(a.store.settings.value.rays).toBe(500);
  });
});

describe("scene arrivals (the view frames on them)", () => {
  it("count cases, typed handles, links, exercises and the page's scenes, not drags or keys", () => {
    const a = app();
    const n = () => a.store.sceneArrivals.value;
    a.actions.setHandle("P", [0.1, 0.2, 1]);
    expect(n()).toBe(0);
    a.actions.openCase(CASES[0]!);
    expect(n()).toBe(1);
    a.actions.typeHandle("P", [0.3, 0.2, 1]);
    expect(n()).toBe(2);
    a.actions.setScene({ P: [0.3, 0.3, 1] }, "page");
    expect(n()).toBe(3);
    a.actions.applyLink(parseHash("#P=0.2,0.2,2"));
    expect(n()).toBe(4);
    a.actions.dealExercise(DEFAULT_SCENE);
    expect(n()).toBe(5);
    a.actions.typeHandle("P", [0, 0, 0, 0]);
    expect(n()).toBe(5);
  });
});

describe("the exercise's answers go through answerExercise", () => {
  it("judges against Python's answer for the scene on screen and counts", () => {
    const a = app({ questions: 2, pass: 0.5 });
    expect(a.actions.answerExercise("hit").ok).toBe(false); // Python has not answered yet
    a.actions.receiveResult(answerWith({ status: "inside", behind: false }));
    expect(a.actions.answerExercise("hit").ok).toBe(true);
    expect(a.store.exercise.value).toMatchObject({
      right: 1,
      asked: 1,
      last: { question: 1, answer: "hit", expected: "hit", right: true, estimate: null },
    });
    expect(a.store.exercise.value.last!.scene).toEqual(a.store.scene.value);
    expect(a.actions.answerExercise("none", { u: 0.2, v: Number.NaN }).ok).toBe(true);
    expect(a.store.exercise.value).toMatchObject({ right: 1, asked: 2, last: { right: false, estimate: null } });
    // The set of 2 is complete: the grade is final.
    expect(a.actions.answerExercise("hit").ok).toBe(false);
    expect(a.store.exercise.value.asked).toBe(2);
  });

  it("refuses an answer to a scene Python has not answered (it trails the scene)", () => {
    const a = app();
    a.actions.receiveResult(answerWith());
    a.actions.setHandle("P", [0.1, 0.1, 1]);
    expect(a.actions.answerExercise("miss").ok).toBe(false);
    expect(a.store.exercise.value.asked).toBe(0);
  });

  it("resumes a kept score only when it is one and fits the set", () => {
    const a = app({ questions: 3 });
    expect(a.actions.resumeExercise({ right: 4, asked: 5 }).ok).toBe(false);
    expect(a.actions.resumeExercise("2/3").ok).toBe(false);
    expect(a.actions.resumeExercise({ right: 1, asked: 2 }).ok).toBe(true);
    expect(a.store.exercise.value).toEqual({ right: 1, asked: 2, last: null });
  });

  it("a link arriving later keeps the course's set and pass mark", () => {
    const a = app({ scorm: true, questions: 3, pass: 0.6, cases: ["clean-hit"] });
    a.actions.applyLink(parseHash("#questions=50&pass=0&scorm=0"));
    expect(a.store.settings.value).toMatchObject({ scorm: true, questions: 3, pass: 0.6, cases: ["clean-hit"] });
  });
});

describe("undo and redo", () => {
  const moved = (a: ReturnType<typeof app>) => a.store.scene.value;

  it("a drag is one step, whatever its moves; Escape leaves nothing to undo", () => {
    const a = app();
    a.actions.startDrag("v2");
    for (let x = 2.1; x < 3; x += 0.1) a.actions.setHandle("v2", [x, 0, 0]);
    a.actions.endDrag();
    expect(a.store.history.value).toEqual({ undo: "dragging v2", redo: null, resettable: true });
    expect(a.actions.undo().ok).toBe(true);
    expect(moved(a)).toEqual(DEFAULT_SCENE);
    expect(a.actions.undo()).toMatchObject({ ok: false });
    expect(a.actions.redo().ok).toBe(true);
    expect(moved(a).v2[0]).toBeGreaterThan(2.8);
    const b = app();
    b.actions.startDrag("P");
    b.actions.setHandle("P", [1, 1, 1]);
    b.actions.cancelDrag();
    expect(b.store.history.value.undo).toBeNull();
  });

  it("typed coordinates, swaps, cases, the page's scenes and links each record one step", () => {
    const a = app();
    a.actions.typeHandle("P", [0.2, 0.2, 1]);
    a.actions.swapV2V3();
    const c = CASES.find((x) => x.mode === "distance")!;
    a.actions.openCase(c);
    expect(a.store.settings.value).toMatchObject({ mode: "distance", preset: c.name });
    a.actions.setScene({ P: [0, 0, 5] }, "page");
    a.actions.applyLink(parseHash("#P=1,1,1"));
    const steps: string[] = [];
    while (a.store.history.value.undo) {
      steps.push(a.store.history.value.undo);
      a.actions.undo();
    }
    expect(steps).toEqual(["the link", "the page's scene", `the case “${c.title}”`, "swapping v2 and v3", "typing P"]);
    expect(moved(a)).toEqual(DEFAULT_SCENE);
    // undoing the case brought its mode and name back too
    expect(a.store.settings.value).toMatchObject({ mode: "ray", preset: null });
    for (let i = 0; i < 5; i++) expect(a.actions.redo().ok).toBe(true);
    expect(moved(a).P).toEqual([1, 1, 1]);
    expect(a.store.history.value.redo).toBeNull();
  });

  it("a run of arrow-key steps on one handle is one step; refusals record nothing", () => {
    const a = app();
    for (let i = 1; i <= 5; i++) a.actions.setHandle("P", [0.5 + i / 10, 0.5, 1.5]);
    a.actions.setHandle("P", [0, 0, "x"]);
    a.actions.typeHandle("v1", [NaN, 0, 0]);
    a.actions.undo();
    expect(moved(a)).toEqual(DEFAULT_SCENE);
    expect(a.store.history.value.undo).toBeNull();
  });

  it("a new change after an undo drops the redo", () => {
    const a = app();
    a.actions.typeHandle("P", [1, 1, 1]);
    a.actions.undo();
    a.actions.typeHandle("P", [2, 2, 2]);
    expect(a.store.history.value.redo).toBeNull();
    expect(a.actions.redo()).toMatchObject({ ok: false });
  });

  it("never moves a locked handle: the page's move of it stays, the rest goes back", () => {
    const a = app({ lock: ["v1"] });
    a.actions.setScene({ v1: [5, 5, 5] }, "page");
    a.actions.typeHandle("P", [1, 1, 1]);
    expect(a.actions.undo().ok).toBe(true); // P back
    expect(moved(a).P).toEqual(DEFAULT_SCENE.P);
    // the only older step moved v1, which is locked: nothing to undo
    expect(a.actions.undo()).toMatchObject({ ok: false });
    expect(moved(a).v1).toEqual([5, 5, 5]);
  });

  it("is refused during a drag", () => {
    const a = app();
    a.actions.typeHandle("P", [1, 1, 1]);
    a.actions.startDrag("v1");
    expect(a.actions.undo()).toMatchObject({ ok: false });
    a.actions.endDrag();
    expect(a.actions.undo().ok).toBe(true);
  });

  it("reset goes back to the scene the page was opened with, keeps locked handles, and is undoable", () => {
    const opened = { ...DEFAULT_SCENE, P: [0.2, 0.3, 2] as const };
    const a = app({ preset: null }, opened);
    expect(a.store.history.value.resettable).toBe(false);
    a.actions.openCase(CASES[1]!);
    a.actions.typeHandle("P", [1, 1, 1]);
    expect(a.actions.resetScene().ok).toBe(true);
    expect(moved(a)).toEqual(opened);
    expect(a.store.settings.value.preset).toBeNull();
    expect(a.store.history.value.undo).toBe("resetting the scene");
    a.actions.undo();
    expect(moved(a).P).toEqual([1, 1, 1]);

    const locked = app({ lock: ["v2"] });
    locked.actions.setScene({ v2: [3, 0, 0] }, "page");
    locked.actions.typeHandle("P", [1, 1, 1]);
    locked.actions.resetScene();
    expect(moved(locked).v2).toEqual([3, 0, 0]);
    expect(moved(locked).P).toEqual(DEFAULT_SCENE.P);
    expect(locked.store.history.value.resettable).toBe(false); // only the locked v2 is off
    expect(app({ lock: ALL }).actions.resetScene()).toMatchObject({ ok: false });
  });

  it("the scene arrives (the view frames it) on undo and redo", () => {
    const a = app();
    a.actions.typeHandle("P", [1, 1, 1]);
    const n = a.store.sceneArrivals.value;
    a.actions.undo();
    a.actions.redo();
    expect(a.store.sceneArrivals.value).toBe(n + 2);
  });
});
