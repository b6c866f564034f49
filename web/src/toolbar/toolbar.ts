// The toolbar in the top bar: undo, redo and reset of the scene, presenter mode, fullscreen,
// theme, sharing (copy link, save image, copy as Python) and the "?" help. Plain buttons, so Tab
// reaches each; the outcome is said in a status line. On a phone they fold into a menu (menu.ts).
import { effect } from "@preact/signals-core";
import { h, setText } from "../ui/dom";
import type { Actions } from "../state/actions";
import type { Store } from "../state/store";
import type { ViewHandle } from "../view";
import { toggleFullscreen } from "../present/presenter";
import { nextThemeChoice } from "../theme/resolve";
import { copyText } from "./clipboard";
import { saveImage } from "./image";
import { permalink } from "./link";
import { pythonSnippet } from "./python";
import { mountHelp } from "./help";
import { keyLabel } from "../inputs/shortcuts";
import { foldMenu } from "./menu";

const THEME_LABEL = { light: "Theme: light", dark: "Theme: dark", auto: "Theme: auto" } as const;

export function mountToolbar(root: HTMLElement, store: Store, actions: Actions, view: ViewHandle): () => void {
  const status = h("span", { class: "toolbar-status", role: "status", "data-testid": "share-status" });
  let clear: ReturnType<typeof setTimeout> | undefined;
  const say = (text: string) => {
    setText(status, text);
    clearTimeout(clear);
    clear = setTimeout(() => setText(status, ""), 4000);
  };
  const button = (testid: string, text: string, title: string, run: () => void | Promise<void>) => {
    const b = h("button", { type: "button", class: "tool", "data-testid": testid, title }, text);
    b.addEventListener("click", () => {
      Promise.resolve()
        .then(run)
        .catch((err: unknown) => say(`Could not ${text.toLowerCase()}: ${err instanceof Error ? err.message : err}`));
    });
    return b;
  };

  const undo = button("undo", "Undo", "Nothing to undo", () => void actions.undo());
  const redo = button("redo", "Redo", "Nothing to redo", () => void actions.redo());
  const reset = button(
    "reset-scene",
    "Reset scene",
    "Back to the scene this page was opened with (Undo brings yours back)",
    () => void actions.resetScene(),
  );
  const history = h("span", { class: "tool-group", "data-history": "" }, undo, redo, reset);
  const help = mountHelp();
  const helpButton = button("help-open", "?", "Gestures and keys (key ?)", () => help.open());
  helpButton.setAttribute("aria-label", "Gestures and keys");

  const present = button("present-toggle", "Present", "Presenter mode: large type, high contrast (key P)", () =>
    actions.togglePresent(),
  );
  const fullscreen = button("fullscreen", "Fullscreen", "Fullscreen (key F)", () => toggleFullscreen());
  const theme = button("theme-toggle", THEME_LABEL.auto, "Light, dark, or follow the system", () => {
    actions.setTheme(nextThemeChoice(store.settings.peek().theme));
  });
  const share = h(
    "span",
    { class: "tool-group", "data-share": "" },
    button("copy-link", "Copy link", "Copy a link to this scene, step and mode", async () => {
      await copyText(permalink(store));
      say("Link copied.");
    }),
    button("save-image", "Save image", "Download a PNG of the view with the numbers", async () => {
      await saveImage(view, store);
      say("Image saved.");
    }),
    button("copy-python", "Copy as Python", "Copy a numpy script that computes the same α, u, v", async () => {
      await copyText(pythonSnippet(store.scene.peek()));
      say("Python copied: paste it into a notebook.");
    }),
  );
  if (view.kind === "flat") {
    // No WebGL canvas to picture: say so on the button rather than fail on a click.
    const save = share.querySelector<HTMLButtonElement>('[data-testid="save-image"]')!;
    save.disabled = true;
    save.title = "Save image needs the 3D view, and WebGL is off in this browser";
  }
  // On a phone all of it sits behind one "☰ Menu" button; the status line goes with it.
  const menu = foldMenu(root);
  menu.panel.append(history, present, fullscreen, theme, share, helpButton, status);
  // These change the whole page: the menu gets out of the way (help keeps it, to hand focus back).
  for (const b of [present, fullscreen]) b.addEventListener("click", () => menu.close());
  root.replaceChildren(menu.button, menu.panel);

  const stop = effect(() => {
    const s = store.settings.value;
    setText(present, s.present ? "Exit presenter (P)" : "Present");
    present.setAttribute("aria-pressed", String(s.present));
    setText(theme, THEME_LABEL[s.theme ?? "auto"]);
    theme.hidden = s.present; // presenter mode has its own high-contrast theme
  });
  const stopHistory = effect(() => {
    const { undo: back, redo: forward, resettable } = store.history.value;
    // aria-disabled, not disabled: the buttons stay in the Tab order as the history changes.
    reset.setAttribute("aria-disabled", String(!resettable));
    const mac = /Mac|iPhone|iPad/.test(navigator.platform);
    undo.setAttribute("aria-disabled", String(back === null));
    redo.setAttribute("aria-disabled", String(forward === null));
    undo.title =
      back === null ? "Nothing to undo" : `Undo ${back} (${keyLabel({ keys: ["z"], modifiers: "mod" }, mac)})`;
    redo.title =
      forward === null
        ? "Nothing to redo"
        : `Redo ${forward} (${keyLabel({ keys: ["z"], modifiers: "mod+shift" }, mac)})`;
  });
  return () => {
    stop();
    stopHistory();
    help.dispose();
    menu.dispose();
    clearTimeout(clear);
    root.replaceChildren();
  };
}
