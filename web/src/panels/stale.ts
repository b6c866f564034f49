// Is the shown answer Python's answer to the scene on screen? The verdict's data-current says so
// at once (the test hook); the panels keep the last answer and mark it "updating" once it is
// late (store.late), so a drag that Python keeps up with never flickers.
import { effect, type ReadonlySignal } from "@preact/signals-core";
import type { Store } from "../state/store";
import type { Result } from "../state/result";
import { sameScene } from "../state/scene";

export interface ShownAnswer {
  panel: HTMLElement;
  /** The answer this panel shows now. */
  shown: ReadonlySignal<Result | null>;
}

export function mountStale(store: Store, panels: readonly ShownAnswer[], verdict: HTMLElement): () => void {
  const stops = [
    effect(() => {
      const result = store.result.value;
      verdict.dataset.current = String(result !== null && sameScene(result.scene, store.scene.value));
    }),
    ...panels.map(({ panel, shown }) =>
      effect(() => {
        const result = shown.value;
        const late = store.late.value && result !== null && !sameScene(result.scene, store.scene.value);
        panel.classList.toggle("stale", late); // no mutation when it already is so
      }),
    ),
  ];
  return () => {
    for (const stop of stops) stop();
    for (const { panel } of panels) panel.classList.remove("stale");
  };
}
