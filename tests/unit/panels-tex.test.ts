import { describe, expect, it } from "vitest";
import katex from "katex";
import { KATEX_OPTIONS } from "../../web/src/ui/katex-block";
import type { Intersection } from "../../web/src/state/result";
import { DEFAULT_ANSWER } from "./fixtures";
import {
  paint,
  texColumn,
  texDeterminant,
  texEdges,
  texInverse,
  texMatrix,
  texNumericSystem,
  texPointAlphaFormula,
  texPointUVFormula,
  texPointValue,
  texRearranged,
  texSolution,
  texSolutionSymbolic,
  texSymbolicSystem,
  texTuple,
} from "../../web/src/panels/tex";

// Python's answer for the default scene: v1 = 0, v2 = (2,0,0), v3 = (0,2,0), P = (0.5,0.5,1.5), r = (0.1,0.1,−1).
const hit: Intersection = DEFAULT_ANSWER.intersect;
const parallel: Intersection = {
  ...hit,
  status: "parallel",
  alpha: null,
  u: null,
  v: null,
  det: 0,
  inverse: null,
  cond: null,
  point: null,
  point_uv: null,
};

/** KaTeX must accept every string the panels build, with the panels' options (throwOnError: true here). */
const parses = (tex: string) => {
  let html = "";
  expect(() => (html = katex.renderToString(tex, { ...KATEX_OPTIONS, throwOnError: true }))).not.toThrow();
  // An untrusted \htmlClass would not throw: KaTeX writes it out in its error colour instead.
  // No colour is written into the markup at all: the classes take the theme's.
  expect(html).not.toContain("color:");
  expect(html).not.toContain("katex-error");
};

/** A plain number as texNumber writes it: one text run, with a true minus. */
const T = (s: string) => `\\text{${s.replace("-", "−")}}`;

describe("panels TeX builders", () => {
  it("all parse in KaTeX, for a hit and for the parallel case", () => {
    for (const x of [hit, parallel]) {
      for (const tex of [
        texSymbolicSystem(),
        texRearranged(),
        texEdges(x),
        texNumericSystem(x),
        texInverse(x),
        texDeterminant(x),
        texSolutionSymbolic(),
        texSolution(x),
        texPointAlphaFormula(),
        texPointUVFormula(),
        texPointValue(x.point),
      ])
        parses(tex);
    }
  });

  it("writes the lecture's system with coloured columns −r, e12, e13", () => {
    const tex = texSymbolicSystem();
    expect(tex).toContain(`-${paint("r", "\\vec{r}")}`);
    expect(tex).toContain(paint("e12", "\\vec{e}_{12}"));
    expect(tex).toContain(paint("e13", "\\vec{e}_{13}"));
    expect(tex).toContain("\\alpha \\\\ u \\\\ v");
    expect(tex).toContain("\\vec{P}");
    expect(tex).toContain("\\vec{v}_1");
  });

  it("colours the numeric matrix by column and formats numbers with texNumber", () => {
    const tex = texMatrix(hit.matrix, ["r", "e12", "e13"]);
    expect(tex).toBe(
      "\\begin{bmatrix} " +
        [
          [-0.1, 2, 0],
          [-0.1, 0, 2],
          [1, 0, 0],
        ]
          .map((row) => row.map((x, j) => paint((["r", "e12", "e13"] as const)[j]!, T(String(x)))).join(" & "))
          .join(" \\\\ ") +
        " \\end{bmatrix}",
    );
    expect(tex).toContain("{\\htmlClass{c-r}{\\text{−0.1}}}");
  });

  it("colours by class, not by value: the markup is the same in every theme", () => {
    const html = katex.renderToString(texSymbolicSystem(), KATEX_OPTIONS);
    expect(html).toContain('class="enclosing c-r"');
    expect(html).toContain('class="enclosing c-e12"');
    expect(html).not.toMatch(/color:/);
  });

  it("trusts only the colour classes: no other HTML extension, link or class", () => {
    for (const tex of [
      "\\htmlStyle{color:red}{x}",
      "\\htmlId{a}{x}",
      "\\htmlClass{evil}{x}",
      "\\href{https://a.b}{x}",
    ]) {
      const html = katex.renderToString(tex, KATEX_OPTIONS);
      expect(html).not.toContain('class="enclosing');
      expect(html).not.toContain("<a ");
      expect(html).not.toContain('id="a"');
    }
  });

  it("folds −0 and uses ×10^k for tiny and huge numbers", () => {
    expect(texColumn([-0, 1.5e-7, 123456])).toBe(
      `\\begin{bmatrix} ${T("0")} \\\\ ${T("1.5×10⁻⁷")} \\\\ ${T("1.235×10⁵")} \\end{bmatrix}`,
    );
    expect(texTuple([2, 0, -1])).toBe(`(${T("2")},\\, ${T("0")},\\, ${T("-1")})`);
  });

  it("shows e12, e13 and n = e12 × e13 with numbers in their colours", () => {
    const tex = texEdges(hit);
    expect(tex).toContain(paint("e12", `(${T("2")},\\, ${T("0")},\\, ${T("0")})`));
    expect(tex).toContain(paint("e13", `(${T("0")},\\, ${T("2")},\\, ${T("0")})`));
    expect(tex).toContain(paint("n", `(${T("0")},\\, ${T("0")},\\, ${T("4")})`));
    expect(tex).toContain("\\times");
    // n is e12 × e13 itself (length 4 here), so not n̂; det = −r · n.
    expect(tex).toContain(paint("n", "\\vec{n}"));
    expect(tex).not.toContain("\\hat{n}");
    expect(texDeterminant(hit)).toContain(`\\cdot ${paint("n", "\\vec{n}")}`);
  });

  it("shows the inverse, or that there is none because det = 0", () => {
    expect(texInverse(hit)).toContain(
      `^{-1} = \\begin{bmatrix} ${T("0")} & ${T("0")} & ${T("1")} \\\\ ${T("0.5")} & ${T("0")} & ${T("0.05")}`,
    );
    expect(texInverse(parallel)).toContain("\\text{does not exist: } \\det = 0");
    expect(texInverse({ inverse: null, det: 1e-18 })).toContain("\\det = \\text{1×10⁻¹⁸} \\approx 0");
  });

  it("gives det = −r · n, and the condition number only when Python sent one", () => {
    expect(texDeterminant(hit)).toContain("\\cdot");
    expect(texDeterminant(hit)).toContain(`= ${T("4")}`);
    expect(texDeterminant(hit)).toContain(`\\kappa = ${T("2.013")}`);
    expect(texDeterminant(parallel)).not.toContain("kappa");
  });

  it("writes the solution as inverse × rhs = [α u v] with Python's numbers", () => {
    const tex = texSolution(hit);
    expect(tex.startsWith(`= \\begin{bmatrix} ${T("0")} & ${T("0")} & ${T("1")}`)).toBe(true);
    expect(tex).toContain(
      `\\begin{bmatrix} ${T("0.5")} \\\\ ${T("0.5")} \\\\ ${T("1.5")} \\end{bmatrix} = \\begin{bmatrix} ${T("1.5")} \\\\ ${T("0.325")} \\\\ ${T("0.325")}`,
    );
    expect(texSolution(parallel)).toContain("no solution");
  });

  it("writes the crossing point both ways, in the point's colour", () => {
    expect(texPointAlphaFormula()).toContain("\\alpha\\,");
    expect(texPointUVFormula()).toContain("\\vec{v}_1 + u\\,");
    expect(texPointValue([0.65, 0.65, 0])).toContain(paint("point", T("0.65")));
    expect(texPointValue(null)).toBe("= \\text{—}");
  });
});
