// The code editor of the Python tab: CodeMirror 6 with Python highlighting, one document per
// solver file. Loaded with a dynamic import only when the tab first opens (start-up stays fast).
import { EditorView, basicSetup } from "codemirror";
import { EditorState } from "@codemirror/state";
import { python } from "@codemirror/lang-python";

export interface CodeEditor {
  /** Shows file `name` (its edited text, if edited). */
  show(name: string): void;
  /** The text of every file, as edited. */
  files(): Record<string, string>;
  /** Replaces every document (Reset). */
  reset(files: Record<string, string>): void;
  /** Whether any file differs from `original`. */
  edited(original: Record<string, string>): boolean;
}

/**
 * @param onChange called with the file's whole text after every edit (the tab saves it at once)
 */
export function createEditor(
  parent: HTMLElement,
  files: Record<string, string>,
  first: string,
  onChange: (name: string, text: string) => void = () => {},
): CodeEditor {
  const changes = EditorView.updateListener.of((update) => {
    if (update.docChanged) onChange(current, update.state.doc.toString());
  });
  const extensions = [basicSetup, python(), EditorView.lineWrapping, changes];
  let states = new Map<string, EditorState>();
  const load = (all: Record<string, string>) => {
    states = new Map(Object.entries(all).map(([name, doc]) => [name, EditorState.create({ doc, extensions })]));
  };
  load(files);
  let current = first;
  const view = new EditorView({ state: states.get(first)!, parent });
  const save = () => states.set(current, view.state);

  return {
    show(name) {
      if (name === current || !states.has(name)) return;
      save();
      current = name;
      view.setState(states.get(name)!);
    },
    files() {
      save();
      return Object.fromEntries([...states].map(([name, state]) => [name, state.doc.toString()]));
    },
    reset(all) {
      load(all);
      view.setState(states.get(current) ?? states.values().next().value!);
    },
    edited(original) {
      save();
      return [...states].some(([name, state]) => state.doc.toString() !== original[name]);
    },
  };
}
