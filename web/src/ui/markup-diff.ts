// Two renderings of one equation (KaTeX's markup) that differ only in their text: which text
// runs changed. Pure string work, so katex-block.ts can patch text nodes instead of replacing
// the markup, and so it is unit-tested without a DOM.

/** Tags, kept by split() at the odd indices. KaTeX escapes `>` inside attribute values. */
const TAG = /(<[^>]*>)/;

const ENTITIES: Record<string, string> = { amp: "&", lt: "<", gt: ">", quot: '"', apos: "'", nbsp: "\u00a0" };

/** Markup text back to the characters a text node holds. */
export function decodeText(text: string): string {
  return text.replace(/&(#x[\da-f]+|#\d+|[a-z]+);/gi, (whole, name: string) => {
    if (name[0] !== "#") return ENTITIES[name.toLowerCase()] ?? whole;
    const code = name[1] === "x" || name[1] === "X" ? parseInt(name.slice(2), 16) : parseInt(name.slice(1), 10);
    return String.fromCodePoint(code);
  });
}

export interface TextChanges {
  /** Non-empty text runs in the markup: the text nodes its DOM has, in document order. */
  count: number;
  /** [index among those runs, new text] for each run that changed. */
  texts: [number, string][];
}

/** The text runs that differ, or null when the tags (or which runs are empty) differ. */
export function textDiff(before: string, after: string): TextChanges | null {
  if (before === "") return null;
  const a = before.split(TAG);
  const b = after.split(TAG);
  if (a.length !== b.length) return null;
  const texts: [number, string][] = [];
  let count = 0;
  for (let i = 0; i < a.length; i++) {
    const x = a[i]!;
    const y = b[i]!;
    if (i % 2 === 1) {
      if (x !== y) return null;
      continue;
    }
    if ((x === "") !== (y === "")) return null;
    if (x === "") continue;
    if (x !== y) texts.push([count, decodeText(y)]);
    count++;
  }
  return { count, texts };
}
