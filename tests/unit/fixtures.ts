// Python's real answer for the default scene (tests/py/test_fixtures.py keeps it true).
import fixture from "../fixtures/default-answer.json";
import type { ClosestPoint, Intersection, Result } from "../../web/src/state/result";
import type { Scene } from "../../web/src/state/scene";

export const DEFAULT_ANSWER = fixture.answer as unknown as { ok: true; intersect: Intersection; closest: ClosestPoint };

/** A Result for the default scene, with some intersection fields replaced. */
export const answerWith = (x: Partial<Intersection> = {}): Result => ({
  ...DEFAULT_ANSWER,
  intersect: { ...DEFAULT_ANSWER.intersect, ...x },
  scene: fixture.scene as unknown as Scene,
  ms: 1,
});
