// The mode switch: one ray P + αr, the distance from P to the triangle (r = n̂), a fan of rays
// from P, or a ray through a solid mesh. Writes settings.mode (mode=… in the link).
import { effect } from "@preact/signals-core";
import { h } from "../ui/dom";
import type { Actions } from "../state/actions";
import type { Store } from "../state/store";

const CHOICES = [
  { mode: "ray", label: "Ray crossing" },
  { mode: "distance", label: "Distance from P" },
  { mode: "fan", label: "Ray fan" },
  { mode: "solid", label: "Solid (mesh)" },
] as const;

export function mountModeSwitch(root: HTMLElement, store: Store, actions: Actions): () => void {
  const buttons = CHOICES.map(({ mode, label }) => {
    const b = h("button", { type: "button", "data-testid": `mode-${mode}`, "data-mode": mode }, label);
    b.addEventListener("click", () => actions.setMode(mode));
    return b;
  });
  const group = h("div", { class: "mode-switch", role: "group", "aria-label": "What to compute" }, ...buttons);
  root.append(group);
  const stop = effect(() => {
    const mode = store.settings.value.mode;
    document.body.dataset.mode = mode; // lesson.css shows the panels of this mode
    for (const b of buttons) b.setAttribute("aria-pressed", String(b.dataset.mode === mode));
  });
  return () => {
    stop();
    group.remove();
  };
}
