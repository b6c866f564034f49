// Page-wide keyboard shortcuts (walkthrough steps, presenter mode, …) in one place, so every
// feature registers its keys here and none of them fights a text box or a focused handle.

export interface Shortcut {
  /** KeyboardEvent.key values, e.g. ["ArrowRight", "PageDown"]. Letters match either case. */
  keys: readonly string[];
  /** What it does, for the keyboard help. */
  description: string;
  run: (event: KeyboardEvent) => void;
}

const shortcuts: Shortcut[] = [];

/** Targets that use the keys themselves: text boxes, code editors, the focused handle names. */
function ownsKeys(target: EventTarget | null): boolean {
  if (!(target instanceof Element)) return false;
  return Boolean(target.closest("input, textarea, select, [contenteditable], .cm-editor, .handle-name"));
}

const matches = (shortcut: Shortcut, event: KeyboardEvent) =>
  shortcut.keys.some((key) => (key.length === 1 ? key.toLowerCase() === event.key.toLowerCase() : key === event.key));

function onKeyDown(event: KeyboardEvent): void {
  if (event.defaultPrevented || event.ctrlKey || event.metaKey || event.altKey || ownsKeys(event.target)) return;
  const shortcut = shortcuts.find((s) => matches(s, event));
  if (!shortcut) return;
  event.preventDefault();
  shortcut.run(event);
}

let listening = false;

/** Adds a shortcut; returns a function that removes it. */
export function addShortcut(shortcut: Shortcut): () => void {
  if (!listening) {
    window.addEventListener("keydown", onKeyDown);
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
