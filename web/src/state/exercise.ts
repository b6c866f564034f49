// The exercise's record: what the student answered and the score so far, held in the store so
// that everything reporting it (the exercise panel, raytri:answer, a course's grade book) reads
// one source. Pure: the judging and the score math are unit-tested.
import type { Intersection } from "./result";
import type { Scene } from "./scene";
import type { Settings } from "./settings";

export type Guess = "hit" | "miss" | "none";
export const GUESSES: readonly Guess[] = ["hit", "miss", "none"];

/** One answered question. */
export interface ExerciseAnswer {
  /** 1 for the first question of the session. */
  question: number;
  /** The scene asked about (the one Python answered). */
  scene: Scene;
  answer: Guess;
  /** Python's answer. */
  expected: Guess;
  right: boolean;
  /** The harder level's estimate of (u, v), when one was given. */
  estimate: { u: number; v: number } | null;
}

export interface ExerciseState {
  right: number;
  asked: number;
  /** The latest answer (null after a resume: the score came back, not the question). */
  last: ExerciseAnswer | null;
}

export const EMPTY_EXERCISE: ExerciseState = { right: 0, asked: 0, last: null };

/** The right answer to "does the ray hit the triangle?", from Python's intersection. */
export function expectedGuess(x: Pick<Intersection, "status" | "behind">): Guess {
  if (x.status === "parallel" || x.status === "degenerate") return "none";
  return x.status === "inside" && !x.behind ? "hit" : "miss";
}

/** A stored score, if it is one: whole numbers, 0 ≤ right ≤ asked. */
export function parseScore(value: unknown): { right: number; asked: number } | null {
  if (typeof value !== "object" || value === null) return null;
  const { right, asked } = value as Record<string, unknown>;
  const count = (n: unknown): n is number => Number.isSafeInteger(n) && (n as number) >= 0;
  return count(right) && count(asked) && right <= asked ? { right, asked } : null;
}

/** How many questions the set has: questions=N, else one per chosen case, else no end. */
export function questionCount(settings: Pick<Settings, "questions" | "cases">): number | null {
  return settings.questions ?? (settings.cases ? settings.cases.length : null);
}

export type LessonStatus = "incomplete" | "passed" | "failed";

export interface Grade {
  right: number;
  asked: number;
  /** The set's length, or null when it has none (the exercise goes on). */
  questions: number | null;
  /** The pass mark, a fraction of the set (0.8: 80 %). */
  pass: number;
  /** 0–100, two decimals: right answers out of the set (unanswered count as wrong), or out of those asked. */
  raw: number;
  /** incomplete until the whole set is answered; then passed or failed against the pass mark. */
  status: LessonStatus;
  /** Every question of the set is answered: the grade is final. */
  done: boolean;
}

export function gradeOf(
  state: Pick<ExerciseState, "right" | "asked">,
  settings: Pick<Settings, "questions" | "cases" | "pass">,
): Grade {
  const questions = questionCount(settings);
  const { right, asked } = state;
  const out = questions ?? asked;
  const raw = out === 0 ? 0 : Math.round((10000 * right) / out) / 100;
  const done = questions !== null && asked >= questions;
  // A small allowance so that 8 of 10 meets pass=0.8 despite binary fractions.
  const status: LessonStatus = !done ? "incomplete" : right / questions >= settings.pass - 1e-9 ? "passed" : "failed";
  return { right, asked, questions, pass: settings.pass, raw, status, done };
}
