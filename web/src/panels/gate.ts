// Rendering pace: every answer is rendered at once, except while a handle is dragged, when
// the costly KaTeX blocks render at most once per interval (the newest answer wins). Letting
// go renders the last answer immediately.
import { effect } from "@preact/signals-core";
import type { Store } from "../state/store";

export interface Gate {
  /** Asks for a render; `render` runs now, or later during a drag. */
  request(): void;
  dispose(): void;
}

/** `render` must read signals with .peek() only (it may run inside this gate's effect). */
export function createGate(store: Store, render: () => void, intervalMs = 50): Gate {
  let timer: ReturnType<typeof setTimeout> | null = null;
  let pending = false;
  let lastAt = -Infinity;

  const cancel = () => {
    if (timer !== null) clearTimeout(timer);
    timer = null;
  };
  const run = () => {
    cancel();
    pending = false;
    lastAt = performance.now();
    render();
  };
  const stop = effect(() => {
    if (store.dragging.value === null && pending) run();
  });
  return {
    request() {
      if (store.dragging.peek() === null) return run();
      pending = true;
      if (timer !== null) return;
      const wait = lastAt + intervalMs - performance.now();
      if (wait <= 0) run();
      else timer = setTimeout(run, wait);
    },
    dispose() {
      cancel();
      stop();
    },
  };
}
