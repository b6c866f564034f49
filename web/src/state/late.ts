// Is Python's answer late? It trails the scene on screen for a frame or two in every drag;
// marking each of those moments "updating" would flicker and restyle the panels twice a frame.
// So an answer counts as late only once it has trailed the scene for LATE_MS.
import { effect } from "@preact/signals-core";
import { sameScene } from "./scene";
import type { Store } from "./store";

export const LATE_MS = 150;

/** Keeps `store.late` up to date; returns a function that stops it. */
export function trackLate(store: Store, delayMs = LATE_MS): () => void {
  let timer: ReturnType<typeof setTimeout> | null = null;
  const cancel = () => {
    if (timer !== null) clearTimeout(timer);
    timer = null;
  };
  const stop = effect(() => {
    const result = store.result.value;
    const behind = result !== null && !sameScene(result.scene, store.scene.value);
    if (!behind) {
      cancel();
      store.late.value = false;
    } else if (timer === null && !store.late.peek()) {
      timer = setTimeout(() => {
        timer = null;
        store.late.value = true;
      }, delayMs);
    }
  });
  return () => {
    cancel();
    stop();
  };
}
