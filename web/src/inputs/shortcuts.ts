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
  /** "any": also with Shift, Alt, Ctrl or Meta held (the drag's keys); default: none of them. */
  modifiers?: "any";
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

function find(event: KeyboardEvent): Shortcut | undefined {
  const modified = event.ctrlKey || event.metaKey || event.altKey;
  const usable = (s: Shortcut) =>
    matches(s, event) && (event.type === "keydown" || s.keyup === true) && (!modified || s.modifiers === "any");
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
