// The small help overlay in a corner of the stage, a "reset view" button, and the line on what
// may be moved when handles are locked. Plain DOM, text through textContent.
import { HANDLE_NAMES } from "../state/scene";
import type { Settings } from "../state/settings";
const LONG =
  "Drag a sphere to move it · Shift+drag up/down: depth · X/Y/Z while dragging: along an axis · " +
  "Esc: cancel · drag the background to orbit, wheel/pinch to zoom";
const SHORT = "Drag a sphere · Shift: depth · X/Y/Z: axis · pinch: zoom";

export function createHint(root: HTMLElement, onResetView: () => void): () => void {
  const hint = document.createElement("div");
  hint.className = "rt-hint";
  hint.dataset.testid = "view-hint";
  const long = document.createElement("span");
  long.className = "rt-hint-long";
  long.textContent = LONG;
  const short = document.createElement("span");
  short.className = "rt-hint-short";
  short.textContent = SHORT;
  hint.append(long, short);

  const reset = document.createElement("button");
  reset.type = "button";
  reset.className = "rt-reset-view";
  reset.dataset.testid = "reset-view";
  reset.textContent = "Reset view";
  reset.title = "Frame the triangle and the ray again";
  reset.addEventListener("click", onResetView);

  root.append(hint, reset);
  return () => {
    reset.removeEventListener("click", onResetView);
    hint.remove();
    reset.remove();
  };
}

const listNames = (names: readonly string[]): string =>
  names.length <= 1 ? (names[0] ?? "") : `${names.slice(0, -1).join(", ")} and ${names[names.length - 1]}`;

/**
 * The one line that says what may be moved when the embedding page fixed some handles
 * ("You can move P and r · v1, v2 and v3 are fixed by this page"), and its short form for a
 * narrow frame ("You can move P and r"); null with no lock. Distance mode has no r to drag,
 * solid mode no triangle.
 */
export function lockHintText(settings: Pick<Settings, "lock" | "mode">): { long: string; short: string } | null {
  if (settings.lock.length === 0) return null;
  const shown = HANDLE_NAMES.filter(
    (name) => !(settings.mode === "distance" && name === "r") && !(settings.mode === "solid" && name[0] === "v"),
  );
  const free = shown.filter((name) => !settings.lock.includes(name));
  const fixed = shown.filter((name) => settings.lock.includes(name));
  if (fixed.length === 0) return null;
  const fixedText = `${listNames(fixed)} ${fixed.length === 1 ? "is" : "are"} fixed by this page`;
  if (free.length === 0) return { long: `Nothing can be moved here: ${fixedText}`, short: "Nothing can be moved here" };
  const short = `You can move ${listNames(free)}`;
  return { long: `${short} · ${fixedText}`, short };
}

export function createLockHint(root: HTMLElement): { update(settings: Settings): void; dispose(): void } {
  const line = document.createElement("div");
  line.className = "rt-lock-hint";
  line.dataset.testid = "lock-hint";
  line.hidden = true;
  const long = document.createElement("span");
  long.className = "rt-lock-long";
  const short = document.createElement("span");
  short.className = "rt-lock-short";
  line.append(long, short);
  root.append(line);
  return {
    update(settings) {
      const text = lockHintText(settings);
      line.hidden = text === null;
      long.textContent = text?.long ?? "";
      short.textContent = text?.short ?? "";
    },
    dispose: () => line.remove(),
  };
}
