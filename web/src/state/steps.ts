// The walkthrough's shape as state needs it: each step's id and the mode it is about (the last
// three are the distance from a point). lesson/steps.ts holds the steps' words and equations and
// is checked against this list by a unit test. Code names a step by its id, never by its place:
// a step added to the lecture moves the places of those after it.
import type { Mode } from "./settings";

export const STEP_LIST = [
  { id: "triangle", mode: "ray" },
  { id: "face-on", mode: "ray" },
  { id: "edges", mode: "ray" },
  { id: "barycentric", mode: "ray" },
  { id: "ray", mode: "ray" },
  { id: "equal", mode: "ray" },
  { id: "rearrange", mode: "ray" },
  { id: "matrix", mode: "ray" },
  { id: "inverse", mode: "ray" },
  { id: "crossing", mode: "ray" },
  { id: "inside", mode: "ray" },
  { id: "distance-1", mode: "distance" },
  { id: "distance-2", mode: "distance" },
  { id: "distance-3", mode: "distance" },
] as const satisfies readonly { id: string; mode: Exclude<Mode, "fan"> }[];

export type StepId = (typeof STEP_LIST)[number]["id"];

export const STEP_MODES: readonly Exclude<Mode, "fan">[] = STEP_LIST.map((s) => s.mode);

export const STEP_COUNT = STEP_LIST.length;

/** The 0-based place of the step `id` in the walkthrough. */
export const stepIndex = (id: StepId): number => STEP_LIST.findIndex((s) => s.id === id);

export const clampStep = (n: number): number => Math.min(STEP_COUNT - 1, Math.max(0, Math.round(n)));
