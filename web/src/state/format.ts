// Every number the page shows is formatted here, so panels, lists and inputs agree.

/** A short human-readable number: 4 significant digits, exponent form for very large/small. */
export function formatNumber(x: number | null | undefined, digits = 4): string {
  if (x === null || x === undefined) return "—";
  if (!Number.isFinite(x)) return String(x);
  if (x === 0) return "0"; // also folds −0
  const abs = Math.abs(x);
  if (abs >= 1e5 || abs < 1e-3) {
    const [mantissa, exponent] = x.toExponential(digits - 1).split("e");
    return `${trimZeros(mantissa ?? "")}e${Number(exponent)}`;
  }
  const fixed = x.toPrecision(digits);
  return fixed.includes("e") ? String(Number(fixed)) : trimZeros(fixed);
}

/** formatNumber for reading: with a true minus (−), as in the lecture. */
export const displayNumber = (x: number | null | undefined, digits = 4): string =>
  formatNumber(x, digits).replace("-", "−");

function trimZeros(s: string): string {
  return s.includes(".") ? s.replace(/\.?0+$/, "") : s;
}

const SUPERSCRIPT: Record<string, string> = {
  "-": "⁻",
  "0": "⁰",
  "1": "¹",
  "2": "²",
  "3": "³",
  "4": "⁴",
  "5": "⁵",
  "6": "⁶",
  "7": "⁷",
  "8": "⁸",
  "9": "⁹",
};

/**
 * The same number for KaTeX. Every number is one text run with a true minus (−) and, for very
 * large or small ones, ×10 with a superscript exponent (×10⁻⁷) in the same run: its sign, digits
 * and notation then change without changing KaTeX's markup, so a drag rewrites the text in place
 * (ui/katex-block.ts) instead of rebuilding the equation.
 */
export function texNumber(x: number | null | undefined, digits = 4): string {
  const s = formatNumber(x, digits);
  if (s === "—") return "\\text{—}";
  const m = /^(-?[\d.]+)e(-?\d+)$/.exec(s);
  const shown = m ? `${m[1]}×10${[...(m[2] ?? "")].map((c) => SUPERSCRIPT[c]).join("")}` : s;
  return `\\text{${shown.replace("-", "−")}}`;
}

/** A vector as "(x, y, z)" for plain text and screen readers. */
export const formatVec = (v: readonly number[] | null | undefined, digits = 4): string =>
  v ? `(${v.map((x) => formatNumber(x, digits)).join(", ")})` : "—";

/** The exact value for a text box or a link: the shortest string that reads back to x. */
export const exactNumber = (x: number): string => (Object.is(x, -0) ? "0" : String(x));
