// Keeps the URL hash and the Scene in step: a pasted link or back/forward sets the Scene; a
// changed Scene is written back (debounced, and not mid-drag, so history is not flooded).
import { effect } from "@preact/signals-core";
import { parseHash, sceneToHash } from "../state/hash";
import { sameScene } from "../state/scene";
import type { Store } from "../state/store";

const WRITE_DELAY_MS = 250;

export function syncHash(store: Store): () => void {
  let timer: ReturnType<typeof setTimeout> | undefined;

  const onHashChange = () => {
    const parsed = parseHash(location.hash);
    store.notices.value = parsed.problems;
    if (!sameScene(parsed.scene, store.scene.value)) store.scene.value = parsed.scene;
  };
  window.addEventListener("hashchange", onHashChange);

  const stopEffect = effect(() => {
    const scene = store.scene.value;
    if (store.dragging.value) return;
    clearTimeout(timer);
    timer = setTimeout(() => {
      const current = parseHash(location.hash);
      // A link stays as typed (bad values too, so the notice can quote them) until the scene moves.
      if (sameScene(current.scene, scene)) return;
      history.replaceState(history.state, "", sceneToHash(scene, current.extra));
    }, WRITE_DELAY_MS);
  });

  return () => {
    clearTimeout(timer);
    stopEffect();
    window.removeEventListener("hashchange", onHashChange);
  };
}
