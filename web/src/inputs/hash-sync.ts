// Keeps the URL hash and the Scene + Settings in step: a pasted link or back/forward sets them;
// a change is written back (debounced, and not mid-drag, so history is not flooded).
import { effect } from "@preact/signals-core";
import type { Actions } from "../state/actions";
import { parseHash, toHash } from "../state/hash";
import { sameScene } from "../state/scene";
import { sameSettings } from "../state/settings";
import type { Store } from "../state/store";

const WRITE_DELAY_MS = 250;

export function syncHash(store: Store, actions: Actions): () => void {
  let timer: ReturnType<typeof setTimeout> | undefined;

  const onHashChange = () => actions.applyLink(parseHash(location.hash));
  window.addEventListener("hashchange", onHashChange);

  const stopEffect = effect(() => {
    const scene = store.scene.value;
    const settings = store.settings.value;
    if (store.dragging.value) return;
    clearTimeout(timer);
    timer = setTimeout(() => {
      const current = parseHash(location.hash);
      const written = toHash(scene, settings);
      // A link stays as typed (bad values too, so the notice can quote them) until something
      // moves; unknown keys are dropped as soon as the page writes the link.
      if (
        current.unknownKeys.length === 0 &&
        sameScene(current.scene, scene) &&
        sameSettings(current.settings, settings)
      )
        return;
      if (location.hash !== written) history.replaceState(history.state, "", written);
    }, WRITE_DELAY_MS);
  });

  return () => {
    clearTimeout(timer);
    stopEffect();
    window.removeEventListener("hashchange", onHashChange);
  };
}
