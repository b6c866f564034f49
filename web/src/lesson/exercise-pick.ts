// The exercise's scenes: every ray case of the gallery (clean hits, the three misses, a vertex,
// an edge, α < 0, parallel, in the plane, degenerate, nearly parallel) and random scenes around
// the default triangle, so boundary and parallel cases come up, not only easy ones. Pure.
import { CASES } from "../cases/cases";
import type { Scene, Vec3 } from "../state/scene";
import type { Intersection } from "../state/result";

export type Guess = "hit" | "miss" | "none";

/** A scene for the exercise; `random` in [0, 1) as from Math.random (injectable for tests). */
export function pickScene(random: () => number = Math.random): Scene {
  const fixed = CASES.filter((c) => c.mode === "ray");
  if (random() < 0.5) return fixed[Math.floor(random() * fixed.length)]!.scene;
  // "+ 0" folds −0 (Math.round(-0.04) is −0) into 0, as a link would write it.
  const r1 = (lo: number, hi: number) => Math.round((lo + (hi - lo) * random()) * 10) / 10 + 0;
  const P: Vec3 = [r1(-0.5, 2), r1(-0.5, 2), r1(0.5, 2.5)];
  const r: Vec3 = [r1(-0.6, 0.6), r1(-0.6, 0.6), -1];
  return { v1: [0, 0, 0], v2: [2, 0, 0], v3: [0, 2, 0], P, r };
}

/** The right answer to "does the ray hit the triangle?", from Python's intersection. */
export function expectedGuess(x: Pick<Intersection, "status" | "behind">): Guess {
  if (x.status === "parallel" || x.status === "degenerate") return "none";
  return x.status === "inside" && !x.behind ? "hit" : "miss";
}

/** The walkthrough step that explains Python's verdict (indices into STEPS). */
export function explainingStep(x: Pick<Intersection, "status" | "behind">): number {
  if (x.status === "degenerate") return 1; // n = e12 × e13 = 0
  if (x.status === "parallel") return 7; // no inverse: det = 0
  if (x.behind) return 3; // α < 0 is behind P on p(α) = P + αr
  return 9; // the inside test
}
