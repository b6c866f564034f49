// The first visit's one line, "Start here → Walkthrough": dismissible, and remembered in
// localStorage (never shown again once dismissed or followed). Not in an embedded page, in
// presenter mode, or when the link opens a step, a case or a mode of its own.
import { effect } from "@preact/signals-core";
import { readItem, writeItem } from "../offline/storage";
import type { Actions } from "../state/actions";
import type { Settings } from "../state/settings";
import type { Store } from "../state/store";
import { h } from "../ui/dom";

export const WELCOME_KEY = "raytri:welcome-seen";

/** Whether the prompt shows for a page opened with these settings (stored: WELCOME_KEY's value). */
export function wantsWelcome(settings: Settings, stored: string | null): boolean {
  return (
    stored === null &&
    !settings.embed &&
    !settings.present &&
    settings.step === null &&
    settings.preset === null &&
    settings.mode === "ray"
  );
}

export function mountWelcome(root: HTMLElement, store: Store, actions: Actions): () => void {
  if (!wantsWelcome(store.settings.peek(), readItem("local", WELCOME_KEY))) {
    root.hidden = true;
    return () => {};
  }
  const start = h("button", { type: "button", class: "welcome-start", "data-testid": "welcome-start" }, "Walkthrough");
  const dismiss = h(
    "button",
    { type: "button", class: "welcome-dismiss", "data-testid": "welcome-dismiss", "aria-label": "Dismiss" },
    "×",
  );
  root.dataset.testid = "welcome";
  root.replaceChildren(
    h("span", {}, "New here? Start here → "),
    start,
    h("span", { class: "welcome-rest" }, " — the lecture step by step, with live numbers."),
    dismiss,
  );
  root.hidden = false;
  let stop = () => {};
  const done = () => {
    writeItem("local", WELCOME_KEY, "1");
    root.hidden = true;
    root.replaceChildren();
    stop();
  };
  start.addEventListener("click", () => {
    done();
    actions.goToStep(0);
  });
  dismiss.addEventListener("click", done);
  // Opening the walkthrough some other way (its tab, a key) counts too; presenter mode hides it.
  stop = effect(() => {
    const s = store.settings.value;
    if (s.step !== null) done();
    else root.hidden = s.present;
  });
  return () => stop();
}
