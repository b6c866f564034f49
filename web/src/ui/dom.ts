// A tiny element builder: text only through textContent, never innerHTML.

type Attrs = Record<string, string | boolean | undefined>;

export function h<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  attrs: Attrs = {},
  ...children: (Node | string)[]
): HTMLElementTagNameMap[K] {
  const el = document.createElement(tag);
  for (const [name, value] of Object.entries(attrs)) {
    if (value === undefined || value === false) continue;
    if (name === "class") el.className = value === true ? "" : value;
    else el.setAttribute(name, value === true ? "" : value);
  }
  el.append(...children);
  return el;
}

/** Sets textContent only when it changed. */
export function setText(el: HTMLElement, text: string): void {
  if (el.textContent !== text) el.textContent = text;
}

/** A run of text: plain, an italic symbol (u, v, r, n, P, p, α), or a symbol with a subscript (e12, v1). */
export type Segment = { text: string } | { symbol: string; sub?: string };

const SYMBOL = /\b([uvrnPp])\b|\b([ev])(12|13|23|1|2|3)\b|α/g;

/** Splits our own sentences into plain text and the lecture's symbols. Pure (unit-tested). */
export function mathSegments(text: string): Segment[] {
  const out: Segment[] = [];
  let at = 0;
  for (const m of text.matchAll(SYMBOL)) {
    if (m.index > at) out.push({ text: text.slice(at, m.index) });
    out.push(m[2] && m[3] ? { symbol: m[2], sub: m[3] } : { symbol: m[0] });
    at = m.index + m[0].length;
  }
  if (at < text.length) out.push({ text: text.slice(at) });
  return out;
}

/** The segments as nodes: symbols in <i>, subscripts in <sub>; textContent stays the sentence. */
export const mathText = (text: string): (Node | string)[] =>
  mathSegments(text).flatMap((s): (Node | string)[] =>
    "text" in s ? [s.text] : s.sub ? [h("i", {}, s.symbol), h("sub", {}, s.sub)] : [h("i", {}, s.symbol)],
  );
