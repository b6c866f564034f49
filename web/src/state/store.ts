// The one store, as every module but the actions sees it: read-only signals. Only
// state/actions.ts holds the writable signals behind them (tests/unit/one-way.test.ts checks
// that no other module writes one), so every change passes its validation and lock checks.
import type { ReadonlySignal } from "@preact/signals-core";
import type { FanResult } from "./fan";
import type { ExerciseState } from "./exercise";
import type { EngineState, Result } from "./result";
import type { HandleName, Scene } from "./scene";
import type { Settings } from "./settings";
import type { SolidState } from "./solid";

/** What Undo and Redo would bring back, in words ("dragging P"), or null when there is nothing. */
export interface HistoryView {
  readonly undo: string | null;
  readonly redo: string | null;
  /** Whether Reset scene would move anything (a handle not locked is off the opened scene). */
  readonly resettable: boolean;
}

export interface Store {
  readonly scene: ReadonlySignal<Scene>;
  /** Mode, walkthrough step and how the page is shown; in the hash beside the scene. */
  readonly settings: ReadonlySignal<Settings>;
  /** Python's latest answer, tagged with the Scene it answers (it may trail the scene). */
  readonly result: ReadonlySignal<Result | null>;
  readonly engine: ReadonlySignal<EngineState>;
  /** Whether `result` answers the scene on screen: the one place that decides it. */
  readonly current: ReadonlySignal<boolean>;
  /** The answer has trailed the scene for longer than a moment (LATE_MS): dim it as "updating". */
  readonly late: ReadonlySignal<boolean>;
  /** Plain sentences about input that was refused or replaced (a bad link, a locked handle). */
  readonly notices: ReadonlySignal<readonly string[]>;
  /** The handle being dragged right now, if any (the view highlights it, the hash waits). */
  readonly dragging: ReadonlySignal<HandleName | null>;
  /** Python's latest ray fan (mode=fan), tagged with its Scene; null outside fan mode. */
  readonly fan: ReadonlySignal<FanResult | null>;
  /** Whether `fan` answers the scene and the ray count on screen. */
  readonly fanCurrent: ReadonlySignal<boolean>;
  /** Solid mode: the mesh Python holds, the ray's crossings with it, its voxels. */
  readonly solid: ReadonlySignal<SolidState>;
  /**
   * Counts scenes that arrived from outside a drag (a case, a typed coordinate, a link, the
   * exercise, the embedding page); drags and arrow keys leave it. The view frames on each.
   */
  readonly sceneArrivals: ReadonlySignal<number>;
  /** The exercise's score so far and its latest answer (actions.answerExercise). */
  readonly exercise: ReadonlySignal<ExerciseState>;
  /** The undo history, as the toolbar needs it. */
  readonly history: ReadonlySignal<HistoryView>;
}
