// The walkthrough's shape as state needs it: how many steps there are and which mode each
// step is about (the last three are the distance from a point). lesson/steps.ts holds the
// steps' words and equations and is checked against this list by a unit test.
import type { Mode } from "./settings";

export const STEP_MODES: readonly Exclude<Mode, "fan">[] = [
  "ray",
  "ray",
  "ray",
  "ray",
  "ray",
  "ray",
  "ray",
  "ray",
  "ray",
  "ray",
  "distance",
  "distance",
  "distance",
];

export const STEP_COUNT = STEP_MODES.length;

export const clampStep = (n: number): number => Math.min(STEP_COUNT - 1, Math.max(0, Math.round(n)));
