import { describe, expect, it } from "vitest";
import katex from "katex";
import { decodeText, textDiff } from "../../web/src/ui/markup-diff";
import { texMatrix, texNumericSystem } from "../../web/src/panels/tex";
import { DEFAULT_ANSWER } from "./fixtures";

const render = (tex: string) =>
  katex.renderToString(tex, { displayMode: true, output: "htmlAndMathml", strict: "ignore" });

describe("textDiff", () => {
  it("finds the text runs that changed when only numbers moved", () => {
    const before = render(
      texMatrix([
        [1.5, 2, 3],
        [4, 5, 6],
        [7, 8, 9],
      ]),
    );
    const after = render(
      texMatrix([
        [1.25, 2, 3],
        [4, 5, 6],
        [7, 8, 9.5],
      ]),
    );
    const changes = textDiff(before, after);
    expect(changes).not.toBeNull();
    const changed = changes!.texts.map(([, text]) => text);
    // HTML (1.25, 9.5), MathML <mn> (1.25, 9.5) and the TeX annotation.
    expect(changed.filter((t) => t === "1.25")).toHaveLength(2);
    expect(changed.filter((t) => t === "9.5")).toHaveLength(2);
    expect(changed.some((t) => t.includes("1.25") && t.includes("\\begin{bmatrix}"))).toBe(true);
    expect(changes!.count).toBeGreaterThan(changes!.texts.length);
  });

  const M = (first: number, colors: ("r" | null)[] = []) =>
    render(
      texMatrix(
        [
          [first, 2, 3],
          [4, 5, 6],
          [7, 8, 9],
        ],
        colors,
      ),
    );

  it("refuses when the structure changed (a column gets a colour)", () => {
    expect(textDiff(M(1.5), M(1.5, ["r"]))).toBeNull();
    expect(textDiff("", M(1.5))).toBeNull();
  });

  it("lets a number change sign in place (texNumber writes it as one text run)", () => {
    const changes = textDiff(M(1.5), M(-1.5));
    expect(changes?.texts.map(([, text]) => text).filter((t) => t === "−1.5")).toHaveLength(2);
  });

  it("lets a number cross into ×10ᵏ notation and back in place", () => {
    const tiny = textDiff(M(1.5), M(-1.5e-9));
    expect(tiny?.texts.map(([, text]) => text).filter((t) => t === "−1.5×10⁻⁹")).toHaveLength(2);
    expect(textDiff(M(1.5e-9), M(123456))?.texts.map(([, text]) => text)).toContain("1.235×10⁵");
  });

  it("reports no changes for identical markup, and counts the runs the DOM will hold", () => {
    const markup = render(texNumericSystem(DEFAULT_ANSWER.intersect));
    const same = textDiff(markup, markup)!;
    expect(same.texts).toEqual([]);
    const runs = markup.split(/<[^>]*>/).filter((t) => t !== "").length;
    expect(same.count).toBe(runs);
  });

  it("decodes the entities KaTeX writes", () => {
    expect(decodeText("a &amp; b &lt;c&gt; &quot;d&quot; &#x27;e&#39; &nbsp;")).toBe("a & b <c> \"d\" 'e' \u00a0");
  });
});
