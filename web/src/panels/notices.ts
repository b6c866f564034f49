// Plain-text notices about input that was refused or replaced (a malformed link, say).
// The page keeps working; the notice says what happened and can be dismissed.
import { effect } from "@preact/signals-core";
import type { Actions } from "../state/actions";
import type { Store } from "../state/store";

export function mountNotices(container: HTMLElement, store: Store, actions: Actions): () => void {
  return effect(() => {
    const notices = store.notices.value;
    container.hidden = notices.length === 0;
    if (notices.length === 0) return container.replaceChildren();
    const list = document.createElement("ul");
    for (const text of notices) list.append(Object.assign(document.createElement("li"), { textContent: text }));
    const close = Object.assign(document.createElement("button"), { type: "button", textContent: "Dismiss" });
    close.addEventListener("click", () => actions.dismissNotices());
    const title = Object.assign(document.createElement("strong"), { textContent: "Some values could not be used:" });
    container.replaceChildren(title, list, close);
  });
}
