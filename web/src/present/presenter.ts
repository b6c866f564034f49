// Presenter mode (P, the toolbar button, present=1 in the hash) and fullscreen (F). The mode
// itself is a setting; the stylesheets (theme.css) and the view's look react to it. Keys are
// registered in the page-wide registry, so the walkthrough's →/← and PageUp/PageDown keep working.
import type { Store } from "../state/store";
import { addShortcut } from "../inputs/shortcuts";

export function togglePresent(store: Store): void {
  store.settings.value = { ...store.settings.value, present: !store.settings.value.present };
}

/** Fullscreen on or off (the browser may refuse, e.g. in an iframe without allowfullscreen). */
export function toggleFullscreen(root: HTMLElement = document.documentElement): void {
  const done = document.fullscreenElement ? document.exitFullscreen() : root.requestFullscreen?.();
  void done?.catch(() => {});
}

export function registerPresenterKeys(store: Store): () => void {
  const removers = [
    addShortcut({ keys: ["p"], description: "Presenter mode on/off", run: () => togglePresent(store) }),
    addShortcut({ keys: ["f"], description: "Fullscreen on/off", run: () => toggleFullscreen() }),
  ];
  return () => removers.forEach((remove) => remove());
}
