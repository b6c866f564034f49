// TeX for the lecture's equations with Python's numbers. Pure strings (no DOM, no KaTeX),
// so they are unit-tested; katex-block.ts turns them into HTML + MathML.
// Notation as in the lecture: v1 v2 v3, e12 = v2 − v1, e13 = v3 − v1, n = e12 × e13, P, r, α, u, v.
import type { ColorName } from "../state/palette";
import { texNumber } from "../state/format";
import type { Intersection, Matrix3 } from "../state/result";
import type { Vec3 } from "../state/scene";

/**
 * A piece of TeX in the colour of its quantity (the same colour as in the 3D view): a class
 * (c-r, c-e12, …) whose CSS colour is the theme's variable, so the markup never changes with the theme.
 */
export const paint = (name: ColorName, tex: string): string => texClass(`c-${name}`, tex);

/** TeX inside a span of class `name` (KaTeX's \htmlClass; katex-block.ts trusts only c-* classes). */
export const texClass = (name: string, tex: string): string => `{\\htmlClass{${name}}{${tex}}}`;

export const SYM = {
  r: paint("r", "\\vec{r}"),
  e12: paint("e12", "\\vec{e}_{12}"),
  e13: paint("e13", "\\vec{e}_{13}"),
  n: paint("n", "\\vec{n}"),
  /** The unit normal n/|n| (the distance steps); n itself is not of unit length. */
  nHat: paint("n", "\\hat{n}"),
  P: paint("P", "\\vec{P}"),
  p: paint("point", "\\vec{p}"),
  v1: "\\vec{v}_1",
  v2: "\\vec{v}_2",
  v3: "\\vec{v}_3",
} as const;

/** [α u v]ᵀ, the unknowns. */
export const UNKNOWNS = "\\begin{bmatrix} \\alpha \\\\ u \\\\ v \\end{bmatrix}";
/** [−r e12 e13], the matrix by its columns. */
export const MATRIX_SYMBOLIC = `\\begin{bmatrix} -${SYM.r} & ${SYM.e12} & ${SYM.e13} \\end{bmatrix}`;

/** A column vector of numbers, optionally in one colour. */
export function texColumn(v: Vec3, color?: ColorName, digits?: number): string {
  const cells = v.map((x) => (color ? paint(color, texNumber(x, digits)) : texNumber(x, digits)));
  return `\\begin{bmatrix} ${cells.join(" \\\\ ")} \\end{bmatrix}`;
}

/** A row-major 3×3 matrix (matrix[i] is row i, as numpy's tolist()), columns optionally coloured. */
export function texMatrix(m: Matrix3, columnColors: readonly (ColorName | null)[] = [], digits?: number): string {
  const rows = m.map((row) =>
    row
      .map((x, j) => {
        const color = columnColors[j];
        return color ? paint(color, texNumber(x, digits)) : texNumber(x, digits);
      })
      .join(" & "),
  );
  return `\\begin{bmatrix} ${rows.join(" \\\\ ")} \\end{bmatrix}`;
}

/** A vector written as the lecture writes points: (x, y, z). */
export const texTuple = (v: Vec3, digits?: number): string => `(${v.map((x) => texNumber(x, digits)).join(",\\, ")})`;

/** The lecture's system: [−r e12 e13][α u v]ᵀ = [P − v1]. */
export const texSymbolicSystem = (): string =>
  `${MATRIX_SYMBOLIC} ${UNKNOWNS} = \\begin{bmatrix} ${SYM.P} - ${SYM.v1} \\end{bmatrix}`;

/** e12 = v2 − v1, e13 = v3 − v1 and n = e12 × e13, with numbers. */
export function texEdges(x: Pick<Intersection, "e12" | "e13" | "normal">): string {
  return [
    "\\begin{aligned}",
    `${SYM.e12} &= ${SYM.v2} - ${SYM.v1} = ${paint("e12", texTuple(x.e12))} \\\\`,
    `${SYM.e13} &= ${SYM.v3} - ${SYM.v1} = ${paint("e13", texTuple(x.e13))} \\\\`,
    `${SYM.n} &= ${SYM.e12} \\times ${SYM.e13} = ${paint("n", texTuple(x.normal))}`,
    "\\end{aligned}",
  ].join(" ");
}

/** The same system with numbers: columns −r, e12, e13 coloured; right-hand side P − v1. */
export const texNumericSystem = (x: Pick<Intersection, "matrix" | "rhs">): string =>
  `${texMatrix(x.matrix, ["r", "e12", "e13"])} ${UNKNOWNS} = ${texColumn(x.rhs)}`;

/** The inverse with numbers, or that there is none. */
export function texInverse(x: Pick<Intersection, "inverse" | "det">): string {
  if (x.inverse) return `${MATRIX_SYMBOLIC}^{-1} = ${texMatrix(x.inverse)}`;
  const det = x.det === 0 ? "0" : `${texNumber(x.det)} \\approx 0`;
  return `${MATRIX_SYMBOLIC}^{-1}\\ \\text{does not exist: } \\det = ${det}`;
}

/** det[−r e12 e13] = −r · n, and the condition number when Python gave one. */
export function texDeterminant(x: Pick<Intersection, "det" | "cond">): string {
  const det = `\\det ${MATRIX_SYMBOLIC} = -${SYM.r} \\cdot ${SYM.n} = ${texNumber(x.det)}`;
  if (x.cond === null || x.cond === undefined) return det;
  return `\\begin{gathered} ${det} \\\\ \\text{condition number } \\kappa = ${texNumber(x.cond)} \\end{gathered}`;
}

/** The lecture's solution: [α u v]ᵀ = [−r e12 e13]⁻¹ [P − v1] (no numbers; it never changes). */
export const texSolutionSymbolic = (): string =>
  `${UNKNOWNS} = ${MATRIX_SYMBOLIC}^{-1} \\begin{bmatrix} ${SYM.P} - ${SYM.v1} \\end{bmatrix}`;

/** The solution with numbers: = inverse × (P − v1) = [α u v]ᵀ; or that there is none. */
export function texSolution(x: Pick<Intersection, "inverse" | "rhs" | "alpha" | "u" | "v">): string {
  if (!x.inverse || x.alpha === null || x.u === null || x.v === null)
    return `${UNKNOWNS} \\ \\text{: no solution (the matrix has no inverse)}`;
  return `= ${texMatrix(x.inverse)} ${texColumn(x.rhs)} = ${texColumn([x.alpha, x.u, x.v])}`;
}

/** The ray's point: p(α) = P + αr. */
export const texPointAlphaFormula = (): string => `${SYM.p}(\\alpha) = ${SYM.P} + \\alpha\\, ${SYM.r}`;

/** The plane's point: p(u, v) = v1 + u e12 + v e13. */
export const texPointUVFormula = (): string => `${SYM.p}(u, v) = ${SYM.v1} + u\\, ${SYM.e12} + v\\, ${SYM.e13}`;

/** "= (the crossing point)" as a column in the point's colour, or a dash when there is none. */
export const texPointValue = (point: Vec3 | null): string => `= ${point ? texColumn(point, "point") : "\\text{—}"}`;

/** P + αr = v1 + u e12 + v e13 rearranged, unknowns on the left: −αr + u e12 + v e13 = P − v1. */
export const texRearranged = (): string =>
  `-\\alpha\\, ${SYM.r} + u\\, ${SYM.e12} + v\\, ${SYM.e13} = ${SYM.P} - ${SYM.v1}`;
