// The exercise's scenes: every ray case of the gallery (clean hits, the three misses, a vertex,
// an edge, α < 0, parallel, in the plane, degenerate, nearly parallel) and random scenes around
// the default triangle, so boundary and parallel cases come up, not only easy ones. Pure.
import { CASES } from "../cases/cases";
import { sameScene, type Scene, type Vec3 } from "../state/scene";
import type { Intersection } from "../state/result";
import type { Settings } from "../state/settings";
import { stepIndex } from "../state/steps";

export { expectedGuess, type Guess } from "../state/exercise";

/**
 * The scene of question `asked + 1`: the chosen cases in turn (cases=…, round again if the set is
 * longer than the list), else a random one other than `shown` (the scene on screen: a question
 * that is the scene the student already sees would change nothing, and give the answer away).
 */
export function sceneFor(
  settings: Pick<Settings, "cases">,
  asked: number,
  random: () => number = Math.random,
  shown: Scene | null = null,
): Scene {
  const chosen = settings.cases;
  if (!chosen || chosen.length === 0) {
    let scene = pickScene(random);
    // A few more draws at most: an injected random that repeats itself must not hang the page.
    for (let tries = 0; tries < 8 && shown && sameScene(scene, shown); tries++) scene = pickScene(random);
    return scene;
  }
  const name = chosen[asked % chosen.length];
  return CASES.find((c) => c.name === name)?.scene ?? pickScene(random);
}

/** A scene for the exercise; `random` in [0, 1) as from Math.random (injectable for tests). */
export function pickScene(random: () => number = Math.random): Scene {
  const fixed = CASES.filter((c) => c.mode === "ray");
  if (random() < 0.35) return fixed[Math.floor(random() * fixed.length)]!.scene;
  // Tenths, as a student would type them; "+ 0" folds −0 (Math.round(-0.04) is −0) into 0.
  const tenth = (x: number) => Math.round(x * 10) / 10 + 0;
  const rand = (lo: number, hi: number) => lo + (hi - lo) * random();
  const vec = (f: (i: number) => number): Vec3 => [tenth(f(0)), tenth(f(1)), tenth(f(2))];
  // A different triangle each time: v1 anywhere near the origin, the edges long enough to see.
  const v1 = vec((i) => (i < 2 ? rand(-1, 1) : rand(-0.5, 0.5)));
  const e12: Vec3 = [rand(1.2, 3), rand(-1, 1), rand(-0.8, 0.8)];
  const e13: Vec3 = [rand(-1, 1), rand(1.2, 3), rand(-0.8, 0.8)];
  const v2 = vec((i) => v1[i]! + e12[i]!);
  const v3 = vec((i) => v1[i]! + e13[i]!);
  // Aim at a point of the plane with (u, v) around the triangle, from ahead of it or (rarely) past it.
  const u = rand(-0.3, 1.1);
  const v = rand(-0.3, 1.1);
  const q = [0, 1, 2].map((i) => v1[i]! + u * (v2[i]! - v1[i]!) + v * (v3[i]! - v1[i]!));
  const r: Vec3 = vec((i) => (i < 2 ? rand(-0.6, 0.6) : -1));
  const t = random() < 0.15 ? -rand(0.5, 1.5) : rand(1, 2.5);
  const P = vec((i) => q[i]! - t * r[i]!);
  return { v1, v2, v3, P, r };
}

/** The walkthrough step that explains Python's verdict (indices into STEPS). */
export function explainingStep(x: Pick<Intersection, "status" | "behind">): number {
  if (x.status === "degenerate") return stepIndex("edges"); // n = e12 × e13 = 0
  if (x.status === "parallel") return stepIndex("inverse"); // no inverse: det = 0
  if (x.behind) return stepIndex("ray"); // α < 0 is behind P on p(α) = P + αr
  return stepIndex("inside");
}
