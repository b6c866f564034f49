// Presenter mode (P, the toolbar button, present=1 in the hash) and fullscreen (F). The mode
// itself is a setting; the stylesheets (theme.css) and the view's look react to it. Keys are
// registered in the page-wide registry, so the walkthrough's →/← and PageUp/PageDown keep working.
import type { Actions } from "../state/actions";
import { lessonKeysEnabled } from "../state/settings";
import type { Store } from "../state/store";
import { addShortcut } from "../inputs/shortcuts";

/** Fullscreen on or off (the browser may refuse, e.g. in an iframe without allowfullscreen). */
export function toggleFullscreen(root: HTMLElement = document.documentElement): void {
  const done = document.fullscreenElement ? document.exitFullscreen() : root.requestFullscreen?.();
  void done?.catch(() => {});
}

export function registerPresenterKeys(store: Store, actions: Actions): () => void {
  // An embedded page that shows no lesson tabs keeps its keys to itself.
  const removers = [
    addShortcut({
      keys: ["p"],
      description: "Presenter mode on/off",
      run: () => lessonKeysEnabled(store.settings.peek()) && actions.togglePresent(),
    }),
    addShortcut({ keys: ["f"], description: "Fullscreen on/off", run: () => toggleFullscreen() }),
  ];
  return () => removers.forEach((remove) => remove());
}
