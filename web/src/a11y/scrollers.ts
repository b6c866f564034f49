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

export function keepScrollersFocusable(store: Store, root: ParentNode = document): () => void {
  let frame = 0;
  const schedule = () => {
    cancelAnimationFrame(frame);
    frame = requestAnimationFrame(() => update(root));
  };
  const stop = effect(() => {
    void store.result.value;
    void store.settings.value;
    schedule();
  });
  window.addEventListener("resize", schedule);
  // KaTeX's fonts arrive after the first render and widen the equations.
  document.fonts?.addEventListener("loadingdone", schedule);
  void document.fonts?.ready.then(schedule);
  return () => {
    document.fonts?.removeEventListener("loadingdone", schedule);
    stop();
    cancelAnimationFrame(frame);
    window.removeEventListener("resize", schedule);
  };
}
