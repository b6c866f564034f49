// Is the shown answer Python's answer to the scene on screen? The verdict's data-current says so
// at once (the test hook); the panels keep the last answer and mark it "updating" once it is
// late (store.late), so a drag that Python keeps up with never flickers.
import { effect, type ReadonlySignal } from "@preact/signals-core";
import type { Store } from "../state/store";
import type { Result } from "../state/result";

export interface ShownAnswer {
  panel: HTMLElement;
  /** The answer this panel shows now. */
  shown: ReadonlySignal<Result | null>;
}

export function mountStale(store: Store, panels: readonly ShownAnswer[], verdict: HTMLElement): () => void {
  const stops = [
    effect(() => {
      verdict.dataset.current = String(store.current.value);
    }),
    ...panels.map(({ panel, shown }) =>
      effect(() => {
        // Late means the newest answer trails the scene, so what a panel shows (never newer) does too.
        panel.classList.toggle("stale", store.late.value && shown.value !== null); // no mutation when already so
      }),
    ),
  ];
  return () => {
    for (const stop of stops) stop();
    for (const { panel } of panels) panel.classList.remove("stale");
  };
}
