// On a phone the toolbar folds into one "☰ Menu" button (theme.css shows the button and hides
// the panel at ≤ 600 px; wider, the panel is display: contents and the button is not shown).
// A disclosure: aria-expanded on the button, Tab walks into the panel that follows it; Esc, a
// click outside, or focus leaving the toolbar close it.
import { h } from "../ui/dom";

export interface FoldedMenu {
  button: HTMLButtonElement;
  panel: HTMLElement;
  close(): void;
  dispose(): void;
}

export function foldMenu(nav: HTMLElement): FoldedMenu {
  const panel = h("div", { class: "tool-menu", id: "toolbar-menu-panel", "data-testid": "toolbar-menu-panel" });
  const button = h(
    "button",
    {
      type: "button",
      class: "tool tool-menu-button",
      "data-testid": "toolbar-menu",
      "aria-expanded": "false",
      "aria-controls": panel.id,
    },
    "☰ Menu",
  );
  const set = (open: boolean) => {
    button.setAttribute("aria-expanded", String(open));
    nav.toggleAttribute("data-open", open);
  };
  const isOpen = () => nav.hasAttribute("data-open");
  const close = () => {
    if (!isOpen()) return;
    const hadFocus = panel.contains(document.activeElement);
    set(false);
    if (hadFocus) button.focus(); // the focused item is gone from view: focus stays in the toolbar
  };
  button.addEventListener("click", () => set(!isOpen()));
  // The help dialog opens from the menu and hands focus back to its button: inside it is not "outside".
  const inDialog = (t: EventTarget | null) => t instanceof Element && t.closest("dialog") !== null;
  const onKey = (event: KeyboardEvent) => {
    if (event.key !== "Escape" || !isOpen() || document.querySelector("dialog[open]")) return;
    close();
  };
  const onPointer = (event: PointerEvent) => {
    if (!isOpen() || nav.contains(event.target as Node) || inDialog(event.target)) return;
    set(false);
  };
  const onFocusOut = (event: FocusEvent) => {
    const to = event.relatedTarget;
    if (isOpen() && to instanceof Node && !nav.contains(to) && !inDialog(to)) set(false);
  };
  document.addEventListener("keydown", onKey);
  document.addEventListener("pointerdown", onPointer);
  nav.addEventListener("focusout", onFocusOut);
  return {
    button,
    panel,
    close,
    dispose() {
      document.removeEventListener("keydown", onKey);
      document.removeEventListener("pointerdown", onPointer);
      nav.removeEventListener("focusout", onFocusOut);
    },
  };
}
