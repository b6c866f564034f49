// The "Python" tab: the exact source of the solver the worker runs (the py/raytri files the
// build ships, fetched from the same URLs as the worker), in a real editor. Run tries the edited
// files in the worker; an error shows Python's traceback and the last good solver (and result)
// stays; a solver that never returns is stopped by the client's watchdog; Reset restores the
// shipped files in a fresh Python, after asking, and keeps the discarded edits for one undo.
// Edits are saved in the browser as they are typed (saved.ts) and come back when the tab opens.
import { effect } from "@preact/signals-core";
import { h, setText } from "../ui/dom";
import type { SolverClient } from "../solver/client";
import { SOLVER_SOURCES } from "../solver/sources";
import type { Store } from "../state/store";
import type { CodeEditor } from "./editor";
import { forgetEdits, forgetUndo, loadEdits, loadUndo, saveEdit, saveUndo } from "./saved";
import { importWithRetry } from "../offline/chunks";

/** The files in reading order: the lecture's solve first, then what it uses. */
const ORDER = ["intersect.py", "closest.py", "web.py", "tolerance.py", "validate.py", "convert.py", "__init__.py"];
const rank = (name: string) => (ORDER.includes(name) ? ORDER.indexOf(name) : ORDER.length);

async function fetchShipped(): Promise<Record<string, string>> {
  const entries = await Promise.all(
    SOLVER_SOURCES.map(async ({ name, url }) => {
      const response = await fetch(url);
      if (!response.ok) throw new Error(`could not fetch ${name} (HTTP ${response.status})`);
      return [name, await response.text()] as const;
    }),
  );
  return Object.fromEntries(entries.sort((a, b) => rank(a[0]) - rank(b[0])));
}

export interface PythonTab {
  /** Loads the files and the editor the first time the tab opens. */
  open(): void;
  /** The editor's text of every file (the test hook; {} until the tab has opened). */
  files(): Record<string, string>;
  dispose(): void;
}

export function mountPythonTab(root: HTMLElement, store: Store, solver: SolverClient): PythonTab {
  const files = h("div", { class: "py-files", role: "tablist", "aria-label": "Solver files" });
  const editorBox = h("div", { class: "py-editor", "data-testid": "python-editor" });
  const run = h("button", { type: "button", "data-testid": "python-run", disabled: true }, "Run");
  const reset = h("button", { type: "button", "data-testid": "python-reset", disabled: true }, "Reset");
  const status = h("p", {
    class: "py-status",
    "data-testid": "python-status",
    "data-state": "loading",
    role: "status",
  });
  const traceback = h("pre", { class: "py-traceback", "data-testid": "python-traceback", hidden: true });
  // Reset's question and its undo, inline (no modal dialog).
  const ask = h("div", { class: "py-ask", "data-testid": "python-ask", role: "alert", hidden: true });
  root.replaceChildren(
    h(
      "p",
      { class: "muted" },
      "The solver the page runs, file by file, exactly as the build ships it. Edit it and press Run.",
    ),
    files,
    editorBox,
    h("div", { class: "py-actions" }, run, reset, status),
    ask,
    traceback,
  );

  let shipped: Record<string, string> = {};
  let editor: CodeEditor | null = null;
  let running: "shipped" | "edited" = "shipped";
  let started = false;

  const say = (state: string, text: string) => {
    status.dataset.state = state;
    setText(status, text);
  };
  const showTraceback = (text: string | null) => {
    traceback.hidden = text === null;
    traceback.textContent = text ?? "";
  };

  const askWith = (text: string, ...buttons: HTMLButtonElement[]) => {
    ask.replaceChildren(h("span", {}, text), ...buttons);
    ask.hidden = false;
  };
  const closeAsk = () => {
    ask.hidden = true;
    ask.replaceChildren();
  };
  const button = (testid: string, label: string, onClick: () => void) => {
    const b = h("button", { type: "button", "data-testid": testid }, label);
    b.addEventListener("click", onClick);
    return b;
  };
  const fileList = (names: string[]) => names.join(", ");

  async function start(): Promise<void> {
    say("loading", "Loading the solver's files…");
    try {
      // A tab opened before a new deployment asks for an editor chunk the host no longer has.
      const editorChunk = importWithRetry(() => import("./editor")).catch((err: unknown) => {
        throw Object.assign(new Error(String(err instanceof Error ? err.message : err)), { chunk: true });
      });
      const [texts, { createEditor }] = await Promise.all([fetchShipped(), editorChunk]);
      shipped = texts;
      const names = Object.keys(texts);
      const restored = loadEdits(texts);
      editor = createEditor(editorBox, { ...texts, ...restored }, names[0]!, (name, text) =>
        saveEdit(name, text, shipped[name]),
      );
      for (const name of names) {
        const tab = h("button", { type: "button", role: "tab", "data-file": name }, name);
        tab.addEventListener("click", () => {
          editor?.show(name);
          for (const t of files.children) t.setAttribute("aria-selected", String(t === tab));
        });
        tab.setAttribute("aria-selected", String(name === names[0]));
        files.append(tab);
      }
      run.disabled = reset.disabled = false;
      if (loadUndo(shipped))
        askWith(
          "Edits you discarded with Reset are kept for one undo.",
          undoButton(),
          button("python-undo-close", "Dismiss", () => (forgetUndo(), closeAsk())),
        );
      const back = Object.keys(restored);
      say(
        "shipped",
        back.length > 0
          ? `Running the shipped solver. Your saved edits to ${fileList(back)} are back in the editor: press Run to try them.`
          : "Running the shipped solver.",
      );
    } catch (err) {
      const message = err instanceof Error ? err.message : String(err);
      say("error", `The solver's files could not be loaded: ${message}`);
      if ((err as { chunk?: boolean }).chunk)
        askWith(
          "The lab was updated since this page loaded. Reload to get the new version; your saved edits are kept.",
          button("python-reload", "Reload", () => location.reload()),
        );
    }
  }

  async function apply(texts: Record<string, string>, edited: boolean): Promise<void> {
    run.disabled = reset.disabled = true;
    say("running", "Running…");
    // After Python failed (the engine's error state) Run starts a fresh one first.
    if (store.engine.peek().state === "error") await solver.freshStart();
    const outcome = await solver.loadSolver(texts, store.scene.value);
    run.disabled = reset.disabled = false;
    if (outcome.ok) {
      running = edited ? "edited" : "shipped";
      showTraceback(null);
      say(running, edited ? "Running your edited solver." : "Running the shipped solver.");
    } else if ("traceback" in outcome) {
      showTraceback(outcome.traceback);
      say("error", `Python raised an error; the page keeps the last good solver (${running}) and its result.`);
    } else {
      running = "shipped";
      showTraceback(null);
      say(
        "stopped",
        `Your solver was stopped: ${outcome.stopped}. Python restarted with the shipped solver; your edits are still here.`,
      );
    }
  }

  run.addEventListener("click", () => {
    if (!editor) return;
    const texts = editor.files();
    void apply(texts, editor.edited(shipped));
  });
  // Reset is a fresh interpreter (a new worker): nothing an edit did to Python survives it —
  // patched modules, timers that post messages, the memory it took.
  const discard = () => {
    if (!editor) return;
    editor.reset(shipped);
    run.disabled = reset.disabled = true;
    say("running", "Starting a fresh Python with the shipped solver…");
    void solver.freshStart().then((outcome) => {
      run.disabled = reset.disabled = false;
      running = "shipped";
      showTraceback(null);
      if (outcome.ok) say("shipped", "Running the shipped solver, in a fresh Python.");
      else say("error", `Python could not restart: ${"stopped" in outcome ? outcome.stopped : "unknown error"}.`);
    });
  };
  const editedFiles = (): Record<string, string> => {
    const texts = editor?.files() ?? {};
    return Object.fromEntries(Object.entries(texts).filter(([name, text]) => text !== shipped[name]));
  };
  const undoButton = () =>
    button("python-undo", "Undo", () => {
      const edits = loadUndo(shipped) ?? {};
      if (!editor) return;
      editor.reset({ ...shipped, ...edits });
      for (const [name, text] of Object.entries(edits)) saveEdit(name, text, shipped[name]);
      forgetUndo();
      closeAsk();
      say(running, `Your edits to ${fileList(Object.keys(edits))} are back: press Run to try them.`);
    });
  reset.addEventListener("click", () => {
    if (!editor) return;
    const edits = editedFiles();
    if (Object.keys(edits).length === 0) {
      closeAsk();
      return discard();
    }
    askWith(
      `Discard your edits to ${fileList(Object.keys(edits))} and go back to the shipped solver?`,
      button("python-reset-confirm", "Discard edits", () => {
        saveUndo(edits);
        forgetEdits(shipped);
        discard();
        askWith(
          "Your edits were discarded.",
          undoButton(),
          button("python-undo-close", "Dismiss", () => (forgetUndo(), closeAsk())),
        );
      }),
      button("python-reset-cancel", "Keep them", closeAsk),
    );
  });

  // A restart for any other reason (a later hang) also brings back the shipped solver.
  const stop = effect(() => {
    const engine = store.engine.value;
    if (engine.state === "loading" && running === "edited" && status.dataset.state !== "running") {
      running = "shipped";
      say("stopped", "Python restarted, with the shipped solver; your edits are still here — press Run again.");
    }
  });

  return {
    open() {
      if (started) return;
      started = true;
      void start();
    },
    files: () => editor?.files() ?? {},
    dispose() {
      stop();
      root.replaceChildren();
    },
  };
}
