// The handles as a table: each name can be focused and moved with the keyboard, and each
// coordinate is a text box for exact values. Invalid text is refused with a message and the
// scene keeps its last good value.
import { effect } from "@preact/signals-core";
import { exactNumber, formatVec } from "../state/format";
import type { Actions } from "../state/actions";
import { HANDLE_NAMES, numberFromText, type HandleName } from "../state/scene";
import type { Store } from "../state/store";
import { isLocked } from "../state/lock";
import { KEY_HELP, nudge } from "./keys";
import "./coordinates.css";

const LABELS: Record<HandleName, string> = {
  v1: "v1",
  v2: "v2",
  v3: "v3",
  P: "P (ray origin)",
  r: "r (direction)",
};
const AXES = ["x", "y", "z"] as const;

function el<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  props: Record<string, unknown> = {},
): HTMLElementTagNameMap[K] {
  return Object.assign(document.createElement(tag), props);
}

export function mountCoordinates(container: HTMLElement, store: Store, actions: Actions): () => void {
  const heading = el("h2", { textContent: "Coordinates" });
  const help = el("p", { className: "coords-help", id: "coords-help", textContent: `Focus a name: ${KEY_HELP}.` });
  const error = el("p", { className: "coords-error", hidden: true });
  error.setAttribute("role", "alert");
  const table = el("table", { className: "coords" });
  const head = table.createTHead().insertRow();
  for (const text of ["", ...AXES]) head.append(el("th", { textContent: text, scope: "col" }));
  const body = table.createTBody();
  const inputs = new Map<HandleName, HTMLInputElement[]>();
  const names = new Map<HandleName, HTMLButtonElement>();

  for (const name of HANDLE_NAMES) {
    const row = body.insertRow();
    row.dataset.handle = name;
    const th = el("th", { scope: "row" });
    const button = el("button", { type: "button", className: `handle-name handle-${name}`, textContent: LABELS[name] });
    button.dataset.testid = `handle-${name}`;
    button.setAttribute("aria-describedby", "coords-help");
    button.addEventListener("keydown", (event) => {
      const scene = store.scene.peek();
      // Keys move what is drawn: for r that is the ray's tip, so r changes by the same step.
      const next = nudge(scene, scene[name], event);
      if (next === null) return;
      event.preventDefault();
      if (typeof next === "string") actions.notify(`${name}: ${next}.`);
      else actions.setHandle(name, next);
    });
    th.append(button);
    row.append(th);
    names.set(name, button);

    const boxes = AXES.map((axis, i) => {
      const input = el("input", { type: "text", inputMode: "decimal", spellcheck: false, autocomplete: "off" });
      input.setAttribute("aria-label", `${name} ${axis}`);
      input.dataset.testid = `input-${name}-${axis}`;
      const commit = () => {
        const current = store.scene.peek()[name];
        if (input.value === exactNumber(current[i]!)) return;
        const next = [...current];
        next[i] = numberFromText(input.value);
        // The actions check the number and the lock, once, as for every other input.
        const outcome = actions.typeHandle(name, next);
        if (outcome.ok) {
          input.removeAttribute("aria-invalid");
          showError("");
          return;
        }
        input.setAttribute("aria-invalid", "true");
        const kept = `kept ${exactNumber(current[i]!)}`;
        showError(
          Number.isFinite(next[i])
            ? `${name} ${axis}: ${outcome.reason} (${kept})`
            : `${name} ${axis}: “${input.value.slice(0, 40)}” is not a finite number; ${kept}.`,
        );
      };
      input.addEventListener("change", commit);
      // The refused text stays while the user may fix it; leaving the box shows the kept value.
      input.addEventListener("blur", () => {
        if (input.getAttribute("aria-invalid")) input.value = exactNumber(store.scene.value[name][i]!);
      });
      input.addEventListener("keydown", (event) => {
        if (event.key === "Enter") commit();
        if (event.key === "Escape") {
          input.value = exactNumber(store.scene.value[name][i]!);
          input.removeAttribute("aria-invalid");
          showError("");
        }
      });
      const td = row.insertCell();
      td.append(input);
      return input;
    });
    inputs.set(name, boxes);
  }

  function showError(message: string) {
    error.textContent = message;
    error.hidden = message === "";
  }

  container.replaceChildren(heading, table, error, help);

  const stop = effect(() => {
    const scene = store.scene.value;
    for (const name of HANDLE_NAMES) {
      const value = scene[name];
      names
        .get(name)!
        .setAttribute(
          "aria-label",
          `${LABELS[name]}${isLocked(store.settings.value, name) ? " (locked)" : ""} at ${formatVec(value)}`,
        );
      inputs.get(name)!.forEach((input, i) => {
        if (document.activeElement === input) return; // never overwrite what the user is typing
        input.value = exactNumber(value[i]!);
      });
    }
  });
  // Locked handles (lock=…): read-only boxes, and the name says so.
  const stopLock = effect(() => {
    const settings = store.settings.value;
    for (const name of HANDLE_NAMES) {
      const locked = isLocked(settings, name);
      names.get(name)!.closest("tr")!.toggleAttribute("data-locked", locked);
      names.get(name)!.setAttribute("aria-disabled", String(locked));
      for (const input of inputs.get(name)!) input.readOnly = locked;
    }
  });
  return () => {
    stop();
    stopLock();
  };
}
