// Page-wide keyboard shortcuts (walkthrough steps, presenter mode, the drag's axis keys, …) in
// one place, so every feature registers its keys here and none of them fights a text box or a
// focused handle.

export interface Shortcut {
  /** KeyboardEvent.key values, e.g. ["ArrowRight", "PageDown"]. Letters match either case. */
  keys: readonly string[];
  /** What it does, for the keyboard help. */
  description: string;
  run: (event: KeyboardEvent) => void;
  /** Only while this holds (e.g. during a drag); such shortcuts come before the others. */
  when?: () => boolean;
  /**
   * "any": also with Shift, Alt, Ctrl or Meta held (the drag's keys); "mod": with Ctrl (⌘ on a
   * Mac) and without Shift or Alt; "mod+shift": with Ctrl/⌘ and Shift. Default: no Ctrl, Alt or Meta.
   */
  modifiers?: "any" | "mod" | "mod+shift";
  /** Also run on key release (a modifier let go during a drag). */
  keyup?: boolean;
}

const shortcuts: Shortcut[] = [];

/** Text boxes and code editors use every key; a focused handle name uses the arrows. */
function ownsKey(target: EventTarget | null, key: string): boolean {
  if (!(target instanceof Element)) return false;
  if (target.closest("input, textarea, select, [contenteditable], .cm-editor")) return true;
  return key.startsWith("Arrow") && Boolean(target.closest(".handle-name"));
}

const matches = (shortcut: Shortcut, event: KeyboardEvent) =>
  shortcut.keys.some((key) => (key.length === 1 ? key.toLowerCase() === event.key.toLowerCase() : key === event.key));

function modifiersFit(shortcut: Shortcut, event: KeyboardEvent): boolean {
  const mod = event.ctrlKey || event.metaKey;
  switch (shortcut.modifiers) {
    case "any":
      return true;
    case "mod":
      return mod && !event.altKey && !event.shiftKey;
    case "mod+shift":
      return mod && !event.altKey && event.shiftKey;
    default:
      return !mod && !event.altKey;
  }
}

function find(event: KeyboardEvent): Shortcut | undefined {
  const usable = (s: Shortcut) =>
    matches(s, event) && (event.type === "keydown" || s.keyup === true) && modifiersFit(s, event);
  return shortcuts.find((s) => s.when?.() === true && usable(s)) ?? shortcuts.find((s) => !s.when && usable(s));
}

function onKey(event: KeyboardEvent): void {
  if (event.defaultPrevented) return;
  const shortcut = find(event);
  if (!shortcut || (!shortcut.when && ownsKey(event.target, event.key))) return;
  event.preventDefault();
  shortcut.run(event);
}

let listening = false;

/** Adds a shortcut; returns a function that removes it. */
export function addShortcut(shortcut: Shortcut): () => void {
  if (!listening) {
    window.addEventListener("keydown", onKey);
    window.addEventListener("keyup", onKey);
    listening = true;
  }
  shortcuts.push(shortcut);
  return () => {
    const i = shortcuts.indexOf(shortcut);
    if (i >= 0) shortcuts.splice(i, 1);
  };
}

/** Every shortcut, for a help list. */
export const listShortcuts = (): readonly Shortcut[] => shortcuts;

const KEY_NAMES: Record<string, string> = {
  ArrowRight: "→",
  ArrowLeft: "←",
  ArrowUp: "↑",
  ArrowDown: "↓",
  PageDown: "Page Down",
  PageUp: "Page Up",
  Escape: "Esc",
  " ": "Space",
};

/** How a shortcut's keys read in the keyboard help: "→ / Page Down", "Ctrl+Z", "X / Y / Z". */
export function keyLabel(shortcut: Pick<Shortcut, "keys" | "modifiers">, mac = false): string {
  const prefix =
    shortcut.modifiers === "mod"
      ? mac
        ? "⌘"
        : "Ctrl+"
      : shortcut.modifiers === "mod+shift"
        ? mac
          ? "⇧⌘"
          : "Ctrl+Shift+"
        : "";
  return shortcut.keys
    .map((key) => prefix + (KEY_NAMES[key] ?? (key.length === 1 ? key.toUpperCase() : key)))
    .join(" / ");
}
