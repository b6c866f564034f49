// A box that scrolls (a wide equation, the panels column in a small iframe) must be reachable with
// the keyboard so its hidden part can be scrolled into view (WCAG 2.1.1; axe's
// scrollable-region-focusable). Such boxes get tabindex=0 while, and only while, they overflow.
import { effect } from "@preact/signals-core";
import type { Store } from "../state/store";

const SELECTOR = ".tex, .panels";

function update(root: ParentNode): void {
  for (const el of root.querySelectorAll<HTMLElement>(SELECTOR)) {
    const overflows = el.scrollWidth > el.clientWidth || el.scrollHeight > el.clientHeight;
    if (overflows && !el.hasAttribute("tabindex")) {
      el.tabIndex = 0;
      el.dataset.scrollFocus = "";
    } else if (!overflows && el.dataset.scrollFocus !== undefined) {
      el.removeAttribute("tabindex");
      delete el.dataset.scrollFocus;
    }
  }
}

// Measuring forces a layout, so it waits until the page has been quiet for QUIET_MS and never
// runs mid-drag (a drag changes the equations every frame; letting go measures them once).
const QUIET_MS = 200;

export function keepScrollersFocusable(store: Store, root: ParentNode = document): () => void {
  let timer: ReturnType<typeof setTimeout> | undefined;
  const schedule = () => {
    clearTimeout(timer);
    timer = setTimeout(() => {
      if (store.dragging.peek() === null) update(root);
    }, QUIET_MS);
  };
  const stop = effect(() => {
    void store.result.value;
    void store.settings.value;
    void store.dragging.value;
    schedule();
  });
  window.addEventListener("resize", schedule);
  // KaTeX's fonts arrive after the first render and widen the equations.
  document.fonts?.addEventListener("loadingdone", schedule);
  void document.fonts?.ready.then(schedule);
  return () => {
    document.fonts?.removeEventListener("loadingdone", schedule);
    stop();
    clearTimeout(timer);
    window.removeEventListener("resize", schedule);
  };
}
