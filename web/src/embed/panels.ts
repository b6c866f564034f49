// Which panels show: panels=verdict,solution picks them by their data-panel name; embed mode
// without a choice shows the results only. A generated stylesheet, so panels added later
// (the walkthrough's, say) follow the same rule.
import { effect } from "@preact/signals-core";
import { shownPanels } from "../state/settings";
import type { Store } from "../state/store";

export { EMBED_DEFAULT_PANELS, shownPanels } from "../state/settings";

/** CSS hiding every [data-panel] not in `names` (names are validated: letters, digits, dashes). */
export function panelCss(names: readonly string[] | null): string {
  if (names === null) return "";
  const keep = names
    .filter((n) => /^[a-z0-9-]{1,40}$/i.test(n))
    .map((n) => `:not([data-panel="${n}"])`)
    .join("");
  return `[data-panel]${keep}{display:none!important}`;
}

export function mountPanelChoice(store: Store): () => void {
  const style = document.createElement("style");
  style.dataset.owner = "panels";
  document.head.append(style);
  const stop = effect(() => {
    style.textContent = panelCss(shownPanels(store.settings.value));
  });
  return () => {
    stop();
    style.remove();
  };
}
