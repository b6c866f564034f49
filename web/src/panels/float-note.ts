// One line under the verdict when floats and exact arithmetic disagree: the verdict follows the
// exact answer for the numbers as written, and the line says what floats alone would have said
// (a small lesson on rounding: u + v = 1.0000000000000002 for an exact 1).
import { effect } from "@preact/signals-core";
import type { Store } from "../state/store";
import { boundaryText } from "./describe";
import { h, setText } from "../ui/dom";

const WORDS = { inside: "inside", outside: "outside", parallel: "parallel", degenerate: "degenerate" } as const;

export function mountFloatNote(root: HTMLElement, store: Store): () => void {
  const note = h("p", { class: "float-note", "data-testid": "float-note", hidden: true });
  root.append(note);
  const stop = effect(() => {
    const result = store.result.value;
    const x = result?.ok ? result.intersect : null;
    const float = x?.float_verdict ?? null;
    note.hidden = !x || !float;
    note.dataset.decidedBy = x?.decided_by ?? "";
    if (!x || !float) return;
    const said =
      float.status === "inside" && float.boundary ? `inside, ${boundaryText(float.boundary)}` : WORDS[float.status];
    const now = x.status === "inside" && x.boundary ? `inside, ${boundaryText(x.boundary)}` : WORDS[x.status];
    setText(
      note,
      `Floats alone would say “${said}${float.behind ? ", behind P" : ""}”: their u, v are rounded. ` +
        `Exact arithmetic on the numbers as written says “${now}”, and that is the verdict.`,
    );
  });
  return () => {
    stop();
    note.remove();
  };
}
