// Pure parts of the lesson: the walkthrough's steps, the (u, v) inset's map and move, the
// exercise's scenes and answers, the gallery's permalinks.
import { describe, expect, it } from "vitest";
import { STEPS, clampStep, texInsideTest } from "../../web/src/lesson/steps";
import { UV_MAX, UV_MIN, moveAlongPlane, svgToUv, uvToSvg } from "../../web/src/panels/uv-math";
import { expectedGuess, explainingStep, pickScene, sceneFor } from "../../web/src/lesson/exercise-pick";
import { CASES, caseHash } from "../../web/src/cases/cases";
import { parseHash } from "../../web/src/state/hash";
import { slerp } from "../../web/src/lesson/camera-tween";
import { STEP_LIST, type StepId } from "../../web/src/state/steps";
import { heldBack, revealCss } from "../../web/src/lesson/reveal";
import { DEFAULT_SCENE } from "../../web/src/state/scene";

const byId = (id: StepId) => STEPS.find((s) => s.id === id)!;

describe("walkthrough steps", () => {
  it("follow the lecture's order and end with the three distance steps", () => {
    expect(STEPS.map((s) => s.title)).toEqual([
      "Basics of a triangle",
      "A more convenient view",
      "Edge vectors and the normal",
      "Barycentric coordinates (u, v)",
      "The ray p(α) = P + αr",
      "Setting the two equal",
      "Rearranging",
      "Matrix form",
      "Solving with the inverse",
      "The crossing point, both ways",
      "The inside test",
      "Distance to the triangle, step 1",
      "Distance to the triangle, step 2",
      "Distance to the triangle, step 3",
    ]);
    expect(STEPS.slice(-3).every((s) => s.mode === "distance")).toBe(true);
    expect(STEPS.slice(0, -3).every((s) => s.mode === "ray")).toBe(true);
    expect(STEPS.map((s) => s.id)).toEqual(STEP_LIST.map((s) => s.id));
  });

  it("turn the camera face-on on the lecture's “more convenient view”, and build p on the barycentric step", () => {
    expect(STEPS.filter((s) => s.camera === "face-on").map((s) => s.id)).toEqual(["face-on"]);
    expect(STEPS.filter((s) => s.build === "p-uv").map((s) => s.id)).toEqual(["barycentric"]);
  });

  it("have TeX even before Python answers", () => {
    for (const s of STEPS) expect(s.tex(null).length).toBeGreaterThan(5);
  });

  it("write n = e12 × e13 (not unit) and n̂ = n/|n| only in the distance steps", () => {
    const hat = "\\hat{n}";
    const edges = byId("edges");
    expect(edges.tex(null)).not.toContain(hat);
    expect(edges.tex(null)).toContain("\\vec{n}");
    expect(edges.text).toMatch(/lecture writes n̂ = e12 × e13.*unit normal n̂ = n\/\|n\|.*α is not the distance/);
    for (const s of STEPS.slice(0, -3)) expect(s.tex(null)).not.toContain(hat);
    expect(byId("distance-1").tex(null)).toContain(hat);
    expect(byId("distance-1").tex(null)).toContain("\\frac");
    expect(byId("distance-2").tex(null)).toContain(`-${"{\\htmlClass{c-n}{\\hat{n}}}"}`);
  });

  it("say when the inverse exists and what κ means", () => {
    expect(byId("inverse").text).toContain("the ray is not parallel and the triangle is not degenerate");
    expect(byId("inverse").text).toMatch(/κ, the condition number/);
  });

  it("clamp step numbers into the walkthrough", () => {
    expect(clampStep(-3)).toBe(0);
    expect(clampStep(99)).toBe(STEPS.length - 1);
  });

  it("mark each bound of the inside test, with Python's tolerance", () => {
    const inside = texInsideTest(0.25, 0.5, null);
    expect(inside.match(/checkmark/g)).toHaveLength(3);
    const past = texInsideTest(0.75, 0.5, null);
    expect(past.match(/checkmark/g)).toHaveLength(2);
    expect(past).toContain("u + v = \\text{1.25}");
    // −1e−17 is 0 within a rounding bound of 1e−16.
    expect(texInsideTest(-1e-17, 0.5, [0, 1e-16, 1e-16]).match(/checkmark/g)).toHaveLength(3);
    expect(texInsideTest(-1e-17, 0.5, [0, 0, 0]).match(/checkmark/g)).toHaveLength(2);
  });
});

describe("the walkthrough's panels appear as the lecture introduces them", () => {
  const at = (id: StepId, extra: { everything?: boolean; embed?: boolean } = {}) =>
    heldBack({ step: STEP_LIST.findIndex((s) => s.id === id), everything: false, embed: false, ...extra });

  it("hold back the verdict and the numbers until their step", () => {
    expect(at("triangle")).toEqual(["uv-inset", "equation", "inverse", "solution", "verdict", "distance"]);
    expect(at("barycentric")).toEqual(["equation", "inverse", "solution", "verdict", "distance"]);
    expect(at("matrix")).toEqual(["inverse", "solution", "verdict", "distance"]);
    expect(at("inverse")).toEqual(["verdict", "distance"]);
    expect(at("inside")).toEqual(["distance"]);
    expect(at("distance-3")).toEqual([]);
  });

  it("show everything outside the walkthrough, in an embed, or when asked", () => {
    expect(heldBack({ step: null, everything: false, embed: false })).toEqual([]);
    expect(at("triangle", { everything: true })).toEqual([]);
    expect(at("triangle", { embed: true })).toEqual([]);
    expect(revealCss([])).toBe("");
    expect(revealCss(["verdict"])).toBe('[data-panel="verdict"]{display:none!important}');
  });
});

describe("(u, v) inset", () => {
  it("maps (u, v) to pixels and back, v up", () => {
    const [x0, y0] = uvToSvg(0, 0);
    const [x1, y1] = uvToSvg(1, 1);
    expect(x1).toBeGreaterThan(x0);
    expect(y1).toBeLessThan(y0);
    const [u, v] = svgToUv(...uvToSvg(0.3, -0.2));
    expect(u).toBeCloseTo(0.3, 12);
    expect(v).toBeCloseTo(-0.2, 12);
    expect(uvToSvg(UV_MIN, UV_MAX)).toEqual([0, 0]);
  });

  it("moves P by du e12 + dv e13, rounded", () => {
    expect(moveAlongPlane([0.5, 0.5, 1.5], [2, 0, 0], [0, 2, 0], 0.1, -0.05)).toEqual([0.7, 0.4, 1.5]);
    expect(moveAlongPlane([0, 0, 0], [1, 1, 1], [0, 0, 1], 0.12345, 0)).toEqual([0.123, 0.123, 0.123]);
  });
});

describe("exercise", () => {
  it("draws from the gallery's boundary and parallel cases as well as random scenes", () => {
    const seen = new Set<string>();
    let i = 0;
    const rng = () => ((i = (i * 9301 + 49297) % 233280), i / 233280);
    for (let k = 0; k < 400; k++) {
      const s = pickScene(rng);
      const c = CASES.find((c) => JSON.stringify(c.scene) === JSON.stringify(s));
      seen.add(c ? c.name : "random");
    }
    for (const name of ["vertex-hit", "edge-hit", "parallel", "in-plane", "degenerate", "behind", "random"])
      expect(seen).toContain(name);
    expect(seen).not.toContain("distance-face"); // the exercise asks about rays only
  });

  it("never deals the scene already on screen (the default scene is also the clean-hit case)", () => {
    const fixed = CASES.filter((c) => c.mode === "ray");
    const clean = fixed.findIndex((c) => c.name === "clean-hit");
    expect(fixed[clean]!.scene).toEqual(DEFAULT_SCENE);
    // First draws pick the fixed cases and clean-hit among them; the next ones another case.
    const draws = [0.1, (clean + 0.5) / fixed.length, 0.1, (clean + 1.5) / fixed.length];
    const rng = () => draws.shift() ?? 0.5;
    expect(sceneFor({ cases: null }, 0, rng, DEFAULT_SCENE)).toEqual(fixed[clean + 1]!.scene);
    // A teacher's chosen set is dealt as chosen, even when it repeats the scene on screen.
    expect(sceneFor({ cases: ["clean-hit"] }, 0, Math.random, DEFAULT_SCENE)).toEqual(DEFAULT_SCENE);
  });

  it("varies the triangle, not only (0,0,0), (2,0,0), (0,2,0)", () => {
    let i = 3;
    const rng = () => ((i = (i * 9301 + 49297) % 233280), i / 233280);
    const triangles = new Set<string>();
    for (let k = 0; k < 200; k++) {
      const s = pickScene(rng);
      triangles.add(JSON.stringify([s.v1, s.v2, s.v3]));
    }
    expect(triangles.size).toBeGreaterThan(50);
  });

  it("never puts −0 in a scene (the link and the test hooks write it as 0)", () => {
    let i = 7;
    const rng = () => ((i = (i * 9301 + 49297) % 233280), i / 233280);
    for (let k = 0; k < 2000; k++) {
      const s = pickScene(rng);
      const zeros = Object.values(s).flatMap((v) => v.filter((x) => Object.is(x, -0)));
      if (zeros.length > 0) expect(s).toBe("a scene without −0");
    }
  });

  it("expects hit only for a crossing inside and in front of P", () => {
    expect(expectedGuess({ status: "inside", behind: false })).toBe("hit");
    expect(expectedGuess({ status: "inside", behind: true })).toBe("miss");
    expect(expectedGuess({ status: "outside", behind: false })).toBe("miss");
    expect(expectedGuess({ status: "parallel", behind: false })).toBe("none");
    expect(expectedGuess({ status: "degenerate", behind: false })).toBe("none");
    expect(STEPS[explainingStep({ status: "parallel", behind: false })]!.title).toBe("Solving with the inverse");
    expect(STEPS[explainingStep({ status: "outside", behind: false })]!.title).toBe("The inside test");
  });
});

describe("gallery permalinks", () => {
  it("read back to the case's scene, mode and preset", () => {
    for (const c of CASES) {
      const parsed = parseHash(caseHash(c));
      expect(parsed.problems).toEqual([]);
      expect(parsed.scene).toEqual(c.scene);
      expect(parsed.settings.preset).toBe(c.name);
      expect(parsed.settings.mode).toBe(c.mode);
    }
  });
});

describe("camera turn", () => {
  it("slerps between unit directions, staying unit length", () => {
    const mid = slerp([1, 0, 0], [0, 0, 1], 0.5);
    expect(Math.hypot(...mid)).toBeCloseTo(1, 12);
    expect(mid[0]).toBeCloseTo(Math.SQRT1_2, 12);
    expect(slerp([1, 0, 0], [0, 1, 0], 1)).toEqual([0, 1, 0]);
  });
});
