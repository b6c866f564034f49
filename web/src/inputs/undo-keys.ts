// Ctrl+Z / Ctrl+Shift+Z (⌘ on a Mac) undo and redo the scene, through the page's one shortcut
// registry: in a text box or the Python editor the keys stay theirs (the browser's and
// CodeMirror's own undo).
import type { Actions } from "../state/actions";
import { addShortcut } from "./shortcuts";

export function registerUndoKeys(actions: Actions): () => void {
  const removers = [
    addShortcut({
      keys: ["z"],
      modifiers: "mod",
      description: "Undo the last change of the scene",
      run: () => actions.undo(),
    }),
    addShortcut({ keys: ["z"], modifiers: "mod+shift", description: "Redo", run: () => actions.redo() }),
  ];
  return () => removers.forEach((remove) => remove());
}
