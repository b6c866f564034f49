// The small help overlay in a corner of the stage, and a "reset view" button. Plain DOM,
// text through textContent.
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
