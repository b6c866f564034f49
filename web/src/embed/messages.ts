// The postMessage API's messages (README, "Embedding it"): objects whose `type` begins with
// "raytri:". Inbound ones are validated here with the hash's rules; pure, so it is unit-tested.
import type { ClosestPoint, Intersection, Result } from "../state/result";
import { gradeOf, type ExerciseAnswer, type ExerciseState, type LessonStatus } from "../state/exercise";
import { checkScenePatch, type HandleName, type Scene, type Vec3 } from "../state/scene";
import type { Settings } from "../state/settings";

export const PREFIX = "raytri:";

/** Messages the app accepts from its parent page. */
export type Inbound = { type: "raytri:set"; scene: Partial<Record<HandleName, Vec3>> } | { type: "raytri:get" };

/** Messages the app sends to its parent page. */
export type Outbound =
  | { type: "raytri:ready"; versions: Record<string, string> }
  | {
      type: "raytri:result";
      scene: Scene;
      /** Python's intersect(...).to_dict(); null when Python could not solve the scene. */
      result: Intersection | null;
      /** Python's closest_point(...).to_dict() for P; null likewise. */
      closest: ClosestPoint | null;
      /** Why there is no answer, when result is null. */
      error?: string;
      /** "edited" when the student's edited solver (the Python tab) answered, not the shipped one. */
      solver: "shipped" | "edited";
    }
  | AnswerMessage;

/** Sent for every answer to the exercise: what was asked, what was said, and the score so far. */
export interface AnswerMessage extends ExerciseAnswer {
  type: "raytri:answer";
  score: {
    right: number;
    asked: number;
    /** The set's length (questions=N), or null when it has none. */
    questions: number | null;
    /** 0–100, as cmi.core.score.raw. */
    raw: number;
    /** The pass mark, a fraction. */
    pass: number;
    /** As cmi.core.lesson_status: incomplete until the set is done, then passed or failed. */
    status: LessonStatus;
  };
}

/** ours: not a raytri: message at all (another script's), left alone. bad: ours but malformed. */
export type Parsed = { message: Inbound } | { ignored: "not ours" } | { ignored: "bad"; reason: string };

export function parseInbound(data: unknown): Parsed {
  if (typeof data !== "object" || data === null || Array.isArray(data)) return { ignored: "not ours" };
  const type = (data as { type?: unknown }).type;
  if (typeof type !== "string" || !type.startsWith(PREFIX)) return { ignored: "not ours" };
  const bad = (reason: string): Parsed => ({ ignored: "bad", reason });
  if (type === "raytri:get") return { message: { type } };
  if (type !== "raytri:set") return bad(`unknown type ${type.slice(0, 40)}`);
  // The scene's own rule (state/scene.ts), as for a link, a typed number or a case.
  const scene = checkScenePatch((data as { scene?: unknown }).scene);
  return typeof scene === "string" ? bad(scene) : { message: { type, scene } };
}

/** The raytri:result message for one of Python's answers. */
export function resultMessage(result: Result): Outbound {
  const solver = result.solver ?? "shipped";
  return result.ok
    ? { type: "raytri:result", scene: result.scene, result: result.intersect, closest: result.closest, solver }
    : { type: "raytri:result", scene: result.scene, result: null, closest: null, error: result.error, solver };
}

/** The raytri:answer message for the exercise's latest answer (null before any). */
export function answerMessage(
  exercise: ExerciseState,
  settings: Pick<Settings, "questions" | "cases" | "pass">,
): AnswerMessage | null {
  const last = exercise.last;
  if (!last) return null;
  const { right, asked, questions, raw, pass, status } = gradeOf(exercise, settings);
  return {
    type: "raytri:answer",
    question: last.question,
    scene: last.scene,
    answer: last.answer,
    expected: last.expected,
    right: last.right,
    estimate: last.estimate,
    score: { right, asked, questions, raw, pass, status },
  };
}
