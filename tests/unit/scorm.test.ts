// A course's grade book: the package's manifest and launch link, the score math, what is sent to
// the SCORM API and in raytri:answer. The LMS side is tested in tests/e2e/scorm.spec.ts.
import { describe, expect, it } from "vitest";
import { EXERCISE_CASES, launchParameters, launchUrl, manifest } from "../../scripts/scorm-manifest.mjs";
import { answerMessage } from "../../web/src/embed/messages";
import { sceneFor } from "../../web/src/lesson/exercise-pick";
import { scormValues } from "../../web/src/lesson/grade-book";
import { CASES } from "../../web/src/cases/cases";
import { gradeOf, questionCount, type ExerciseState } from "../../web/src/state/exercise";
import { mergeQueryIntoHash } from "../../web/src/embed/params";
import { parseHash } from "../../web/src/state/hash";
import { DEFAULT_SCENE } from "../../web/src/state/scene";
import { DEFAULT_SETTINGS, EXERCISE_CASES as PAGE_CASES } from "../../web/src/state/settings";

const set = (questions: number | null, pass = 0.8, cases: string[] | null = null) => ({ questions, pass, cases });

describe("the score", () => {
  it("counts right answers out of the set, incomplete until the set is done", () => {
    expect(gradeOf({ right: 1, asked: 1 }, set(3, 0.6))).toMatchObject({ raw: 33.33, status: "incomplete" });
    expect(gradeOf({ right: 2, asked: 2 }, set(3, 0.6))).toMatchObject({ raw: 66.67, status: "incomplete" });
    expect(gradeOf({ right: 2, asked: 3 }, set(3, 0.6))).toMatchObject({ raw: 66.67, status: "passed", done: true });
    expect(gradeOf({ right: 1, asked: 3 }, set(3, 0.6))).toMatchObject({ raw: 33.33, status: "failed", done: true });
  });

  it("meets the pass mark exactly (8 of 10 at 0.8, 7 of 10 at 0.7)", () => {
    expect(gradeOf({ right: 8, asked: 10 }, set(10, 0.8)).status).toBe("passed");
    expect(gradeOf({ right: 7, asked: 10 }, set(10, 0.7)).status).toBe("passed");
    expect(gradeOf({ right: 7, asked: 10 }, set(10, 0.8)).status).toBe("failed");
    expect(gradeOf({ right: 0, asked: 10 }, set(10, 0)).status).toBe("passed");
  });

  it("without a set: out of those asked, and never complete", () => {
    expect(gradeOf({ right: 0, asked: 0 }, set(null))).toMatchObject({ raw: 0, status: "incomplete", done: false });
    expect(gradeOf({ right: 3, asked: 4 }, set(null))).toMatchObject({
      raw: 75,
      status: "incomplete",
      questions: null,
    });
  });

  it("a list of cases is a set of that many questions, asked in turn", () => {
    expect(questionCount(set(null, 0.8, ["clean-hit", "parallel"]))).toBe(2);
    expect(questionCount(set(5, 0.8, ["clean-hit", "parallel"]))).toBe(5);
    const byName = (name: string) => CASES.find((c) => c.name === name)!.scene;
    const settings = { cases: ["parallel", "edge-hit"] };
    expect(sceneFor(settings, 0)).toEqual(byName("parallel"));
    expect(sceneFor(settings, 1)).toEqual(byName("edge-hit"));
    expect(sceneFor(settings, 2)).toEqual(byName("parallel"));
  });
});

describe("the SCORM data model", () => {
  it("1.2: score.raw of 0–100 and lesson_status; the score kept in suspend_data", () => {
    const values = Object.fromEntries(scormValues(gradeOf({ right: 2, asked: 3 }, set(3, 0.6)), "1.2"));
    expect(values).toEqual({
      "cmi.core.score.min": "0",
      "cmi.core.score.max": "100",
      "cmi.core.score.raw": "66.67",
      "cmi.core.lesson_status": "passed",
      "cmi.suspend_data": '{"right":2,"asked":3}',
    });
    const first = Object.fromEntries(scormValues(gradeOf({ right: 0, asked: 1 }, set(3)), "1.2"));
    expect(first["cmi.core.lesson_status"]).toBe("incomplete");
  });

  it("2004: completion and success apart, and a scaled score", () => {
    const done = Object.fromEntries(scormValues(gradeOf({ right: 1, asked: 3 }, set(3, 0.6)), "2004"));
    expect(done).toMatchObject({
      "cmi.score.raw": "33.33",
      "cmi.score.scaled": "0.3333",
      "cmi.completion_status": "completed",
      "cmi.success_status": "failed",
    });
    const going = Object.fromEntries(scormValues(gradeOf({ right: 1, asked: 1 }, set(3)), "2004"));
    expect(going).toMatchObject({ "cmi.completion_status": "incomplete", "cmi.success_status": "unknown" });
  });
});

describe("raytri:answer", () => {
  it("carries the question's scene, the answer, right or wrong and the score so far", () => {
    const exercise: ExerciseState = {
      right: 1,
      asked: 2,
      last: { question: 2, scene: DEFAULT_SCENE, answer: "miss", expected: "hit", right: false, estimate: null },
    };
    expect(answerMessage(exercise, set(3, 0.6))).toEqual({
      type: "raytri:answer",
      question: 2,
      scene: DEFAULT_SCENE,
      answer: "miss",
      expected: "hit",
      right: false,
      estimate: null,
      score: { right: 1, asked: 2, questions: 3, raw: 33.33, pass: 0.6, status: "incomplete" },
    });
    expect(answerMessage({ right: 0, asked: 0, last: null }, set(3))).toBeNull();
    // Plain data: it survives postMessage's structured clone as it is.
    const message = answerMessage(exercise, set(3));
    expect(structuredClone(message)).toEqual(message);
  });
});

describe("the link keys of a package launch", () => {
  it("parse, with a notice for each bad value", () => {
    const { settings, problems } = parseHash("#scorm=1&questions=3&pass=60%25&cases=clean-hit,parallel");
    expect(problems).toEqual([]);
    expect(settings).toMatchObject({ scorm: true, questions: 3, pass: 0.6, cases: ["clean-hit", "parallel"] });
    expect(parseHash("#pass=0.75").settings.pass).toBe(0.75);
    for (const [hash, notice] of [
      ["#questions=0", "questions “0” is not a whole number from 1 to 100; ignored."],
      ["#questions=many", "questions “many” is not a whole number"],
      ["#pass=1.5", "pass “1.5” is not a pass mark from 0 to 1"],
      ["#pass=", "pass “” is not a pass mark"],
      ["#cases=clean-hit,distance-face", "cases “clean-hit,distance-face” is not a list of the exercise's cases"],
      ["#scorm=yes", "scorm “yes” is not 1 or 0"],
    ]) {
      const parsed = parseHash(hash!);
      expect(parsed.problems.join(" "), hash).toContain(notice!);
      expect(parsed.settings).toMatchObject({ scorm: false, questions: null, pass: 0.8, cases: null });
    }
  });

  it("come through the query, where an LMS keeps them (a launch link may lose its hash)", () => {
    const hash = mergeQueryIntoHash(launchParameters({ questions: 3, pass: 0.6 }), "");
    const { settings, problems } = parseHash(hash);
    expect(problems).toEqual([]);
    expect(settings).toEqual({ ...DEFAULT_SETTINGS, scorm: true, questions: 3, pass: 0.6 });
  });
});

describe("the package's manifest", () => {
  const files = ["index.html", "assets/index-abc.js", "pyodide/pyodide.asm.wasm"];

  it("knows the same exercise cases as the page", () => {
    expect(EXERCISE_CASES).toEqual(PAGE_CASES);
  });

  it("launch parameters: the set, the pass mark and the cases, checked", () => {
    expect(launchParameters()).toBe("?scorm=1&questions=10&pass=0.8");
    expect(launchParameters({ cases: ["clean-hit", "behind"], pass: 0.5 })).toBe(
      "?scorm=1&questions=2&pass=0.5&cases=clean-hit,behind",
    );
    expect(() => launchParameters({ questions: 0 })).toThrow(/questions/);
    expect(() => launchParameters({ pass: 80 })).toThrow(/pass/);
    expect(() => launchParameters({ cases: ["distance-face"] })).toThrow(/distance-face/);
  });

  it("launch URL: href + parameters, the ADL way", () => {
    expect(launchUrl("index.html", "?scorm=1&pass=0.8")).toBe("index.html?scorm=1&pass=0.8");
    expect(launchUrl("index.html?x=1", "?scorm=1")).toBe("index.html?x=1&scorm=1");
    expect(launchUrl("index.html", "scorm=1")).toBe("index.html?scorm=1");
    expect(launchUrl("index.html", "")).toBe("index.html");
  });

  // Well-formedness and the launch an LMS derives from it are checked by parsing it in the browser
  // (tests/e2e/scorm.spec.ts's host page); here, what it says.
  const attr = (xml: string, tag: string, name: string) =>
    new RegExp(`<${tag}\\b[^>]*\\s${name}="([^"]*)"`).exec(xml)?.[1];

  it("1.2: one SCO launching index.html with the parameters, a mastery score and every file", () => {
    const xml = manifest({ version: "1.2", title: "Lab & co", parameters: launchParameters(), pass: 0.8, files });
    expect(xml).toMatch(/^<\?xml version="1.0" encoding="UTF-8"\?>\n<manifest /);
    expect(xml).toContain("<schemaversion>1.2</schemaversion>");
    expect(attr(xml, "item", "parameters")).toBe("?scorm=1&amp;questions=10&amp;pass=0.8");
    expect(attr(xml, "item", "identifierref")).toBe("lab");
    expect(attr(xml, "resource", "identifier")).toBe("lab");
    expect(xml).toContain("<title>Lab &amp; co</title>");
    expect(xml).toContain("<adlcp:masteryscore>80</adlcp:masteryscore>");
    expect(attr(xml, "resource", "href")).toBe("index.html");
    expect(attr(xml, "resource", "adlcp:scormtype")).toBe("sco");
    expect([...xml.matchAll(/<file href="([^"]+)"\/>/g)].map((m) => m[1])).toEqual(files);
  });

  it("2004: the pass mark as the objective's minimum measure", () => {
    const xml = manifest({
      version: "2004",
      title: "Lab",
      parameters: launchParameters({ pass: 0.6 }),
      pass: 0.6,
      files,
    });
    expect(xml).toContain("<schemaversion>2004 4th Edition</schemaversion>");
    expect(xml).toContain("<imsss:minNormalizedMeasure>0.6</imsss:minNormalizedMeasure>");
    expect(attr(xml, "resource", "adlcp:scormType")).toBe("sco");
    expect(attr(xml, "item", "parameters")).toBe("?scorm=1&amp;questions=10&amp;pass=0.6");
  });
});
