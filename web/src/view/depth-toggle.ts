// Depth on a touch screen, where there is no Shift key: once a finger has picked a handle, a small
// "↕ z" button appears in the view; while it is pressed, a one-finger drag moves a handle along
// the world z axis only (the X/Y/Z drag's axis mode), so its height changes and nothing else.
// Plain DOM; the move itself goes through the drag controller and the named actions (locks apply).
import type { HandleName } from "../state/scene";

export interface DepthToggle {
  /** A finger picked this handle (or the background: null). */
  select(name: HandleName | null): void;
  /** Whether a touch drag moves in z now. */
  active(): boolean;
  dispose(): void;
}

export function createDepthToggle(root: HTMLElement, onChange: () => void): DepthToggle {
  const button = document.createElement("button");
  button.type = "button";
  button.className = "rt-depth";
  button.dataset.testid = "depth-toggle";
  button.hidden = true;
  button.setAttribute("aria-pressed", "false");
  const text = document.createElement("span");
  button.append(text);
  let selected: HandleName | null = null;
  let on = false;

  const show = () => {
    button.hidden = selected === null;
    button.setAttribute("aria-pressed", String(on));
    text.textContent = on ? `↕ z: ${selected ?? ""}` : "↕ z";
    button.title = on
      ? "Drag a sphere up or down to change its height z (tap again: back to free dragging)"
      : "Move a sphere in depth: drag up or down to change its height z";
    button.setAttribute("aria-label", on ? `Depth drag on: dragging ${selected} changes its z` : "Depth drag (z)");
    root.dataset.depthDrag = String(on && selected !== null);
  };
  const toggle = () => {
    on = !on;
    show();
    onChange();
  };
  button.addEventListener("click", toggle);
  root.append(button);
  show();

  return {
    select(name) {
      if (name === null && selected === null) return;
      selected = name;
      if (name === null) on = false; // a tap on the background: back to plain dragging
      show();
    },
    active: () => on && selected !== null,
    dispose() {
      button.removeEventListener("click", toggle);
      button.remove();
    },
  };
}
