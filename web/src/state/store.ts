// The one store. Inputs write `scene`; the solver client writes `result` and `engine`;
// the view and the panels only read (subscribe with effect() from @preact/signals-core).
import { signal, type Signal } from "@preact/signals-core";
import type { FanResult } from "./fan";
import type { EngineState, Result } from "./result";
import type { HandleName, Scene } from "./scene";
import { DEFAULT_SETTINGS, type Settings } from "./settings";

export interface Store {
  scene: Signal<Scene>;
  /** Mode, walkthrough step and how the page is shown; in the hash beside the scene. */
  settings: Signal<Settings>;
  /** Python's latest answer; compare result.scene with scene to know whether it is current. */
  result: Signal<Result | null>;
  engine: Signal<EngineState>;
  /** The answer has trailed the scene for longer than a moment (state/late.ts): dim it. */
  late: Signal<boolean>;
  /** Plain sentences about input that was refused or replaced (a bad link, a bad number). */
  notices: Signal<readonly string[]>;
  /** The handle being dragged right now, if any (the view highlights it, the hash waits). */
  dragging: Signal<HandleName | null>;
  /** Python's latest ray fan (mode=fan), tagged with its Scene; null outside fan mode. */
  fan: Signal<FanResult | null>;
}

export function createStore(scene: Scene, settings: Settings = DEFAULT_SETTINGS): Store {
  return {
    scene: signal(scene),
    settings: signal(settings),
    result: signal(null),
    engine: signal({ state: "loading", stage: "Starting Python…", progress: 0 }),
    late: signal(false),
    notices: signal([]),
    dragging: signal(null),
    fan: signal(null),
  };
}
