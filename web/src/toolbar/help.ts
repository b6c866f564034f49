// The "?" overlay: the gestures and every key the page knows, in a native <dialog>. The keys are
// read from the shortcut registry each time it opens (and the focused-handle keys from
// inputs/keys.ts), so the list is always the one that works; Esc closes it (the dialog's own).
import { addShortcut, keyLabel, listShortcuts } from "../inputs/shortcuts";
import { GESTURES } from "../inputs/gestures";
import { HANDLE_KEYS } from "../inputs/keys";
import { h } from "../ui/dom";

export interface KeyRow {
  keys: string;
  does: string;
}

/** The registry's shortcuts as rows, one per key set (a key registered twice is listed once). */
export function keyRows(mac = false): KeyRow[] {
  const rows: KeyRow[] = [];
  for (const shortcut of listShortcuts()) {
    const keys = keyLabel(shortcut, mac);
    if (!rows.some((row) => row.keys === keys)) rows.push({ keys, does: shortcut.description });
  }
  return rows;
}

const isMac = () => /Mac|iPhone|iPad/.test(navigator.platform || navigator.userAgent);

const table = (caption: string, testid: string, rows: { left: string; right: string }[]) =>
  h(
    "table",
    { class: "help-table", "data-testid": testid },
    h("caption", {}, caption),
    h(
      "tbody",
      {},
      ...rows.map((row) => h("tr", {}, h("th", { scope: "row" }, h("kbd", {}, row.left)), h("td", {}, row.right))),
    ),
  );

export interface Help {
  open(): void;
  close(): void;
  dispose(): void;
}

export function mountHelp(parent: HTMLElement = document.body): Help {
  const dialog = h("dialog", { class: "help", "data-testid": "help", "aria-labelledby": "help-title" });
  parent.append(dialog);

  function fill(): void {
    const close = h("button", { type: "button", class: "tool", "data-testid": "help-close" }, "Close (Esc)");
    close.addEventListener("click", () => dialog.close());
    // Close first: the dialog focuses it on opening, and the list then reads from its top.
    dialog.replaceChildren(
      h("form", { method: "dialog", class: "help-head" }, h("h2", { id: "help-title" }, "Gestures and keys"), close),
      table(
        "Pointer",
        "help-gestures",
        GESTURES.map((g) => ({ left: g.gesture, right: g.does })),
      ),
      table(
        "Keys (anywhere but a text box or the Python editor)",
        "help-keys",
        keyRows(isMac()).map((row) => ({ left: row.keys, right: row.does })),
      ),
      table(
        "A focused name in the Coordinates table",
        "help-handle-keys",
        HANDLE_KEYS.map((k) => ({ left: k.keys, right: k.does })),
      ),
      h("p", { class: "help-note" }, "Tab reaches every control."),
    );
  }

  const open = () => {
    if (dialog.open) return;
    fill();
    dialog.showModal();
  };
  const removeKey = addShortcut({
    keys: ["?"],
    description: "This list of gestures and keys",
    run: () => (dialog.open ? dialog.close() : open()),
  });
  return {
    open,
    close: () => dialog.close(),
    dispose() {
      removeKey();
      dialog.remove();
    },
  };
}
