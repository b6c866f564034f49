// Keeps the URL hash and the Scene + Settings in step: a pasted link or back/forward sets them;
// a change is written back (debounced, and not mid-drag, so history is not flooded).
import { batch, effect } from "@preact/signals-core";
import { parseHash, toHash } from "../state/hash";
import { sameScene } from "../state/scene";
import { sameSettings } from "../state/settings";
import type { Store } from "../state/store";

const WRITE_DELAY_MS = 250;

export function syncHash(store: Store): () => void {
  let timer: ReturnType<typeof setTimeout> | undefined;

  const onHashChange = () => {
    const parsed = parseHash(location.hash);
    batch(() => {
      store.notices.value = parsed.problems;
      if (!sameScene(parsed.scene, store.scene.value)) store.scene.value = parsed.scene;
      if (!sameSettings(parsed.settings, store.settings.value)) store.settings.value = parsed.settings;
    });
  };
  window.addEventListener("hashchange", onHashChange);

  const stopEffect = effect(() => {
    const scene = store.scene.value;
    const settings = store.settings.value;
    if (store.dragging.value) return;
    clearTimeout(timer);
    timer = setTimeout(() => {
      const current = parseHash(location.hash);
      // A link stays as typed (bad values too, so the notice can quote them) until something moves.
      if (sameScene(current.scene, scene) && sameSettings(current.settings, settings)) return;
      history.replaceState(history.state, "", toHash(scene, settings, current.extra));
    }, WRITE_DELAY_MS);
  });

  return () => {
    clearTimeout(timer);
    stopEffect();
    window.removeEventListener("hashchange", onHashChange);
  };
}
