// The tab bar above the panels: Walkthrough / Cases / Python / Exercise, one open at a time (or
// none), so the page stays uncluttered. The walkthrough tab is open exactly when settings.step is
// set (step=N in the hash); the other tabs are page state.
import { effect, signal } from "@preact/signals-core";
import { h } from "../ui/dom";
import type { Actions } from "../state/actions";
import { questionCount } from "../state/exercise";
import type { Store } from "../state/store";

export const TABS = [
  { name: "walkthrough", label: "Walkthrough" },
  { name: "gallery", label: "Cases" },
  { name: "python", label: "Python" },
  { name: "exercise", label: "Exercise" },
] as const;
export type TabName = (typeof TABS)[number]["name"];

export interface TabsOptions {
  /** The section of each tab. */
  panels: Record<TabName, HTMLElement>;
  /** Called when a tab opens (e.g. to load the Python editor lazily) or closes. */
  onOpen?: (name: TabName) => void;
  onClose?: (name: TabName) => void;
}

export function mountTabs(root: HTMLElement, store: Store, actions: Actions, options: TabsOptions): () => void {
  const start = store.settings.value;
  // An exercise set (a course's package, questions=N, cases=…) opens on its first question.
  const open = signal<TabName | null>(
    start.step !== null
      ? "walkthrough"
      : start.scorm || questionCount(start) !== null
        ? "exercise"
        : start.preset
          ? "gallery"
          : null,
  );
  const buttons = TABS.map(({ name, label }) => {
    const b = h(
      "button",
      { type: "button", role: "tab", "data-testid": `tab-${name}`, "data-tab": name, "aria-controls": `${name}-panel` },
      label,
    );
    b.addEventListener("click", () => {
      if (open.value === name) {
        open.value = null;
        if (name === "walkthrough") actions.closeWalkthrough();
        return;
      }
      if (name === "walkthrough") actions.goToStep(0);
      else actions.closeWalkthrough();
      open.value = name;
    });
    return b;
  });
  root.replaceChildren(...buttons);
  root.setAttribute("role", "tablist");

  let last: TabName | null = null;
  const stops = [
    // The hash (step=N, a back/forward) opens or closes the walkthrough.
    effect(() => {
      const step = store.settings.value.step;
      if (step !== null && open.peek() !== "walkthrough") open.value = "walkthrough";
      if (step === null && open.peek() === "walkthrough") open.value = null;
    }),
    effect(() => {
      const name = open.value;
      for (const b of buttons) b.setAttribute("aria-selected", String(b.dataset.tab === name));
      for (const [tab, panel] of Object.entries(options.panels)) panel.hidden = tab !== name;
      if (last && last !== name) options.onClose?.(last);
      if (name && name !== last) options.onOpen?.(name);
      last = name;
    }),
  ];
  return () => {
    for (const stop of stops) stop();
    root.replaceChildren();
  };
}
