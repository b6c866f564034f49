// The right-hand panels and the engine status: mountPanels wires the small modules to the store.
import "katex/dist/katex.min.css";
import "./panels.css";
import type { Store } from "../state/store";
import { mountEngine } from "./engine";
import { mountVerdict } from "./verdict";
import { mountEquation } from "./equation";
import { mountSolution } from "./solution";
import { mountStale } from "./stale";
import { mountFloatNote } from "./float-note";

export { observeTex } from "../ui/katex-block";

export interface PanelElements {
  engine: HTMLElement;
  verdict: HTMLElement;
  equation: HTMLElement;
  solution: HTMLElement;
}

export interface PanelOptions {
  /** Called by the engine's Retry button after Python failed to load. */
  onRetry?: () => void;
}

/** Mounts the engine status and the three panels; returns a function that removes them. */
export function mountPanels(els: PanelElements, store: Store, options: PanelOptions = {}): () => void {
  const equation = mountEquation(els.equation, store);
  const disposers = [
    mountEngine(els.engine, store, options.onRetry),
    mountVerdict(els.verdict, store),
    mountFloatNote(els.verdict, store),
    () => equation.dispose(),
    mountSolution(els.solution, store),
  ];
  const verdict = els.verdict.querySelector<HTMLElement>('[data-testid="verdict"]');
  if (verdict)
    disposers.push(
      mountStale(
        store,
        [
          { panel: els.verdict, shown: store.result },
          { panel: els.equation, shown: equation.shown },
          { panel: els.solution, shown: store.result },
        ],
        verdict,
      ),
    );
  return () => {
    for (const dispose of disposers.reverse()) dispose();
  };
}
