// One displayed equation: renders its TeX with KaTeX (HTML for the eye, MathML for screen
// readers) and skips the work when the TeX did not change, which is most updates in a drag.
import katex from "katex";

const OPTIONS = { throwOnError: false, displayMode: true, output: "htmlAndMathml" } as const;

/** How much KaTeX work the panels did (read by the dev harness to keep updates cheap). */
export const texStats = { renders: 0, skipped: 0, ms: 0 };

export class TexBlock {
  readonly el: HTMLDivElement;
  private last: string | null = null;

  constructor(className = "") {
    this.el = document.createElement("div");
    this.el.className = `tex ${className}`.trim();
  }

  /** Shows `tex` (null hides the block). Returns whether anything was re-rendered. */
  set(tex: string | null): boolean {
    if (tex === this.last) {
      texStats.skipped++;
      return false;
    }
    this.last = tex;
    this.el.hidden = tex === null;
    if (tex === null) {
      this.el.replaceChildren();
      return true;
    }
    const t0 = performance.now();
    this.el.innerHTML = katex.renderToString(tex, OPTIONS); // our own TeX, never user text
    texStats.ms += performance.now() - t0;
    texStats.renders++;
    return true;
  }
}
