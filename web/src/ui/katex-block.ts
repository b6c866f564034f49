// One displayed equation: renders its TeX with KaTeX (HTML for the eye, MathML for screen
// readers). Most updates in a drag change only numbers: then KaTeX's new markup has the same
// tags as the old, and only the changed text nodes are rewritten (no new elements to style
// and lay out). Anything else replaces the markup.
import katex, { type TrustContext } from "katex";
import "../panels/tex.css";
import { textDiff } from "./markup-diff";

/** paint()'s classes: c-r, c-e12, …, c-ok, c-bad (tex.css colours them from the palette). */
const COLOR_CLASS = /^c-[A-Za-z0-9]+$/;

/** How every equation is rendered (exported for the unit tests, which render with it too). */
export const KATEX_OPTIONS = {
  throwOnError: false,
  displayMode: true,
  output: "htmlAndMathml",
  // texNumber writes a true minus (−) in text mode, which KaTeX's fonts have but its tables lack;
  // \htmlClass is how our TeX takes the theme's colours (panels/tex.ts paint).
  strict: (code: string) => (code === "unknownSymbol" || code === "htmlExtension" ? "ignore" : "warn"),
  // Only our colour classes: no other HTML extension, no links, no images.
  trust: (context: TrustContext) => context.command === "\\htmlClass" && COLOR_CLASS.test(context.class),
} as const;

/** What one set() did: skipped (same TeX), patched in place, or rendered anew. */
export type TexWork = "skipped" | "patched" | "rendered";
type TexObserver = (work: TexWork, ms: number) => void;
let observer: TexObserver | null = null;

/** Lets the benchmark count KaTeX's work; the page itself keeps no counters. */
export function observeTex(fn: TexObserver | null): void {
  observer = fn;
}

export class TexBlock {
  readonly el: HTMLDivElement;
  private last: string | null = null;
  private markup = "";

  constructor(className = "") {
    this.el = document.createElement("div");
    this.el.className = `tex ${className}`.trim();
  }

  /** Shows `tex` (null hides the block). Returns whether anything was re-rendered. */
  set(tex: string | null): boolean {
    if (tex === this.last) {
      observer?.("skipped", 0);
      return false;
    }
    this.last = tex;
    this.el.hidden = tex === null;
    if (tex === null) {
      this.markup = "";
      this.el.replaceChildren();
      return true;
    }
    const t0 = performance.now();
    const markup = katex.renderToString(tex, KATEX_OPTIONS); // our own TeX, never user text
    const patched = this.patch(markup);
    if (!patched) this.el.innerHTML = markup;
    this.markup = markup;
    observer?.(patched ? "patched" : "rendered", performance.now() - t0);
    return true;
  }

  /** Rewrites only the text that changed, if the tags are the same; false if they are not. */
  private patch(markup: string): boolean {
    const changes = textDiff(this.markup, markup);
    if (changes === null) return false;
    const walker = document.createTreeWalker(this.el, NodeFilter.SHOW_TEXT);
    const nodes: Text[] = [];
    for (let node = walker.nextNode(); node; node = walker.nextNode()) nodes.push(node as Text);
    if (nodes.length !== changes.count) return false; // the DOM is not what the markup says
    for (const [index, text] of changes.texts) nodes[index]!.data = text;
    return true;
  }
}
