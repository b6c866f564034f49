// The solver engine in the top bar (#engine): loading with stage and progress, ready with
// versions and start-up time, or the error with a Retry button.
import { effect } from "@preact/signals-core";
import type { Store } from "../state/store";
import { engineView } from "./engine-text";
import { h, setText } from "../ui/dom";

export function mountEngine(root: HTMLElement, store: Store, onRetry?: () => void): () => void {
  const spinner = h("span", { class: "engine-spinner", "aria-hidden": "true" });
  const text = h("span", { class: "engine-text" });
  const percent = h("span", { class: "engine-percent", "aria-hidden": "true" });
  const bar = h("progress", { class: "engine-bar", max: "1", "aria-label": "Loading Python" });
  const retry = h("button", { type: "button", class: "engine-retry" }, "Retry");
  if (onRetry) retry.addEventListener("click", onRetry);
  root.replaceChildren(spinner, text, percent, bar, retry);

  const stop = effect(() => {
    const engine = store.engine.value;
    const view = engineView(engine);
    root.dataset.state = view.state;
    root.title = engine.state === "ready" ? readyTitle(engine.versions, engine.fromSnapshot) : "";
    setText(text, view.text);
    setText(percent, view.percent);
    spinner.hidden = bar.hidden = view.progress === null;
    if (view.progress !== null) bar.value = view.progress;
    retry.hidden = view.state !== "error" || !onRetry;
  });
  return () => {
    stop();
    root.replaceChildren();
  };
}

/** Versions, then how Python started (the worker's `start` sentence names any refused snapshot). */
function readyTitle(versions: Record<string, string>, fromSnapshot: boolean): string {
  const { start, ...rest } = versions;
  const list = Object.entries(rest).map(([name, version]) => `${name} ${version}`);
  return list.join(", ") + (start ? `; ${start}` : fromSnapshot ? "; started from a memory snapshot" : "");
}
