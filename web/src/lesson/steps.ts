// The guided walkthrough, step by step in the lecture's order. Pure data and TeX strings
// (no DOM), so every step's equation is unit-tested. The numbers are Python's (store.result).
import { texNumber } from "../state/format";
import type { Result } from "../state/result";
import type { Mode } from "../state/settings";
import type { StepId } from "../state/steps";
import {
  SYM,
  UNKNOWNS,
  paint,
  texClass,
  texColumn,
  texEdges,
  texDeterminant,
  texNumericSystem,
  texPointAlphaFormula,
  texPointUVFormula,
  texPointValue,
  texRearranged,
  texSolution,
  texSolutionSymbolic,
  texSymbolicSystem,
  texTuple,
} from "../panels/tex";

type Answer = Extract<Result, { ok: true }>;

export interface Step {
  /** How code names the step (state/steps.ts); its place in the list may change. */
  id: StepId;
  title: string;
  /** The lecture's words for this step (plain text; symbols are set in italics by mathText). */
  text: string;
  /** The quantities the step speaks about, emphasised in the 3D view. */
  focus: readonly string[];
  /** The mode the step is about: the last three steps are the distance from a point. */
  mode: Exclude<Mode, "fan">;
  /** The step's equation with Python's numbers, or a symbolic one while there is no answer. */
  tex: (answer: Answer | null) => string;
  /** An optional action the step offers: swap two vertices to flip n, or load its examples. */
  action?: "swap" | "distance-cases";
  /** The camera turns to look straight on at the triangle while the step is open. */
  camera?: "face-on";
  /** The 3D view builds p = v1 + u e12 + v e13 as arrows, one after the other. */
  build?: "p-uv";
}

const V = (i: 1 | 2 | 3) => SYM[`v${i}`];

/** The three bounds of the inside test with the current u, v and a tick or cross each. */
export function texInsideTest(u: number | null, v: number | null, tol: readonly number[] | null): string {
  if (u === null || v === null) return "0 \\le u \\le 1 \\quad 0 \\le v \\le 1 \\quad u + v \\le 1";
  const [tu, tv] = [tol?.[1] ?? 0, tol?.[2] ?? 0];
  const mark = (ok: boolean) => (ok ? texClass("c-ok", "\\checkmark") : texClass("c-bad", "\\times"));
  const uOk = u >= -tu && u <= 1 + tu;
  const vOk = v >= -tv && v <= 1 + tv;
  const sOk = u + v <= 1 + tu + tv;
  return [
    "\\begin{aligned}",
    `0 \\le\\ & u = ${texNumber(u)} \\le 1 && ${mark(uOk)} \\\\`,
    `0 \\le\\ & v = ${texNumber(v)} \\le 1 && ${mark(vOk)} \\\\`,
    `& u + v = ${texNumber(u + v)} \\le 1 && ${mark(sOk)}`,
    "\\end{aligned}",
  ].join(" ");
}

export const STEPS: readonly Step[] = [
  {
    id: "triangle",
    title: "Basics of a triangle",
    text: "A triangle may exist with its three vertices v1, v2, v3 distributed at any positions in three-dimensional space. Drag them.",
    focus: ["v1", "v2", "v3"],
    mode: "ray",
    tex: (a) =>
      a
        ? `\\begin{aligned} ${V(1)} &= ${texTuple(a.scene.v1)} \\\\ ${V(2)} &= ${texTuple(a.scene.v2)} \\\\ ${V(3)} &= ${texTuple(a.scene.v3)} \\end{aligned}`
        : `${V(1)} = (v_{1,x}, v_{1,y}, v_{1,z})`,
  },
  {
    id: "face-on",
    title: "A more convenient view",
    text: "The triangle's actual position and orientation do not change, but it is more convenient to look at it straight on: the camera turns until it looks perpendicular onto the triangle's plane (along −n, the normal of the next step). Only your point of view moves; “Back to 3D view” in the view's corner turns it back.",
    focus: ["v1", "v2", "v3"],
    mode: "ray",
    camera: "face-on",
    tex: (a) => {
      const n = a?.intersect.normal;
      const len = n ? Math.hypot(...n) : 0;
      const look = `\\text{looking along } -\\frac{${SYM.n}}{|${SYM.n}|}`;
      if (!n || !(len > 0)) return look;
      return `${look} = ${paint("n", texTuple([-n[0] / len, -n[1] / len, -n[2] / len]))}`;
    },
  },
  {
    id: "edges",
    title: "Edge vectors and the normal",
    text: "Define the edge vectors e12 = v2 − v1 and e13 = v3 − v1. From them the surface normal is n = e12 × e13. The order of the vertices sets the direction of n by the right-hand rule: swap two vertices and n flips. The lecture writes n̂ = e12 × e13, but that n is not of unit length (|n| is twice the triangle's area); the distance steps need the unit normal n̂ = n/|n|, otherwise α is not the distance.",
    focus: ["e12", "e13", "n"],
    mode: "ray",
    action: "swap",
    tex: (a) =>
      a
        ? texEdges(a.intersect)
        : `${SYM.e12} = ${V(2)} - ${V(1)},\\ ${SYM.e13} = ${V(3)} - ${V(1)},\\ ${SYM.n} = ${SYM.e12} \\times ${SYM.e13}`,
  },
  {
    id: "barycentric",
    title: "Barycentric coordinates (u, v)",
    text: "Every point of the triangle's plane is identified by two numbers, the barycentric coordinates (u, v): p = v1 + u e12 + v e13. The point is inside the triangle when 0 ≤ u ≤ 1, 0 ≤ v ≤ 1 and u + v ≤ 1; all other (u, v) lie in the plane but outside the triangle. The arrows in the view build p for the point where the ray crosses the plane: from the origin to v1, then u e12, then v e13, which ends at p.",
    focus: ["e12", "e13", "p"],
    mode: "ray",
    build: "p-uv",
    tex: (a) => {
      const formula = texPointUVFormula();
      const i = a?.intersect;
      if (!i || i.u === null || i.v === null) return formula;
      // Two lines: the numbers under the formula, so the equation fits the panel's width.
      return `\\begin{aligned} ${formula.replace("=", "&=")} \\\\ &= ${texTuple(a.scene.v1)} + ${texNumber(i.u)}\\, ${paint("e12", texTuple(i.e12))} + ${texNumber(i.v)}\\, ${paint("e13", texTuple(i.e13))} \\end{aligned}`;
    },
  },
  {
    id: "ray",
    title: "The ray p(α) = P + αr",
    text: "Now define a point P and a ray direction r. Any point along the ray is p(α) = P + αr: α = 0 is P itself, α > 0 is in front of P, α < 0 behind it.",
    focus: ["P", "r"],
    mode: "ray",
    tex: (a) =>
      a
        ? `${texPointAlphaFormula()} = ${paint("P", texTuple(a.scene.P))} + \\alpha\\, ${paint("r", texTuple(a.scene.r))}`
        : texPointAlphaFormula(),
  },
  {
    id: "equal",
    title: "Setting the two equal",
    text: "The crossing is a point on the ray and in the plane at once. Setting p(α) = p(u, v) gives one vector equation: three equations for the three unknowns α, u, v.",
    focus: ["P", "r", "e12", "e13", "p"],
    mode: "ray",
    tex: () => `${SYM.P} + \\alpha\\, ${SYM.r} = ${V(1)} + u\\, ${SYM.e12} + v\\, ${SYM.e13}`,
  },
  {
    id: "rearrange",
    title: "Rearranging",
    text: "Put all the unknowns on the left and all the knowns on the right.",
    focus: ["r", "e12", "e13", "P"],
    mode: "ray",
    tex: () => texRearranged(),
  },
  {
    id: "matrix",
    title: "Matrix form",
    text: "The columns of the matrix are −r, e12 and e13; the unknowns are α, u, v; the right-hand side is P − v1.",
    focus: ["r", "e12", "e13", "P"],
    mode: "ray",
    tex: (a) =>
      a
        ? `\\begin{gathered} ${texSymbolicSystem()} \\\\ ${texNumericSystem(a.intersect)} \\end{gathered}`
        : texSymbolicSystem(),
  },
  {
    id: "inverse",
    title: "Solving with the inverse",
    text: "Multiply both sides by the inverse of the matrix. The inverse exists only when det ≠ 0: the ray is not parallel and the triangle is not degenerate. κ, the condition number, says how much the rounding of the inputs can grow in α, u, v: near 1 is safe, a huge κ means the ray is nearly parallel.",
    focus: ["r", "e12", "e13"],
    mode: "ray",
    tex: (a) =>
      a
        ? `\\begin{gathered} ${texSolutionSymbolic()} \\\\ ${texSolution(a.intersect)} \\\\ ${texDeterminant(a.intersect)} \\end{gathered}`
        : texSolutionSymbolic(),
  },
  {
    id: "crossing",
    title: "The crossing point, both ways",
    text: "Given α, u, v, the point where the ray crosses the plane is computed either way, p(α) = P + αr or p(u, v) = v1 + u e12 + v e13, and both give the same point.",
    focus: ["p", "P", "r", "e12", "e13"],
    mode: "ray",
    tex: (a) =>
      `\\begin{aligned} ${texPointAlphaFormula()} &${texPointValue(a?.intersect.point ?? null)} \\\\ ${texPointUVFormula()} &${texPointValue(a?.intersect.point_uv ?? null)} \\end{aligned}`,
  },
  {
    id: "inside",
    title: "The inside test",
    text: "The point lies within the triangle if all three conditions hold. Drag a vertex or P and watch u, v and u + v against their bounds.",
    focus: ["p"],
    mode: "ray",
    tex: (a) => texInsideTest(a?.intersect.u ?? null, a?.intersect.v ?? null, a?.intersect.tolerance ?? null),
  },
  {
    id: "distance-1",
    title: "Distance to the triangle, step 1",
    text: "Let the ray direction be the unit normal, r = n̂ = n/|n|: the shortest way from P to the plane of the triangle. With |r| = 1, |α| is the distance from P to the plane.",
    focus: ["P", "n"],
    mode: "distance",
    tex: (a) => {
      const n = a?.intersect.normal;
      const len = n ? Math.hypot(...n) : 0;
      if (!n || !(len > 0)) return `${SYM.r} = ${SYM.nHat} = \\frac{${SYM.n}}{|${SYM.n}|}`;
      return `${SYM.r} = ${SYM.nHat} = \\frac{${SYM.n}}{|${SYM.n}|} = ${paint("n", texTuple([n[0] / len, n[1] / len, n[2] / len]))}`;
    },
  },
  {
    id: "distance-2",
    title: "Distance to the triangle, step 2",
    text: "Solve the same system with −n̂ in place of −r: α, u, v of the foot of the perpendicular from P on the plane.",
    focus: ["P", "n", "e12", "e13"],
    mode: "distance",
    tex: (a) => {
      const system = `${UNKNOWNS} = \\begin{bmatrix} -${SYM.nHat} & ${SYM.e12} & ${SYM.e13} \\end{bmatrix}^{-1} \\begin{bmatrix} ${SYM.P} - ${V(1)} \\end{bmatrix}`;
      const c = a?.closest;
      if (!c || c.alpha === null || c.u === null || c.v === null || !c.foot) return system;
      return `\\begin{gathered} ${system} = ${texColumn([c.alpha, c.u, c.v])} \\\\ \\text{foot} = ${paint("n", texTuple(c.foot))} \\end{gathered}`;
    },
  },
  {
    id: "distance-3",
    title: "Distance to the triangle, step 3",
    text: "If the foot lies outside the triangle, find which point of the triangle is the closest: on an edge or at a vertex. Project the foot onto each edge's line and clamp the projection to the edge (t = (foot − a)·(b − a)/|b − a|², kept within 0 … 1); the nearest of those points is the closest. The shaded plane shows the seven regions that decide it: the face, a strip outside each edge, a wedge outside each vertex. The distance is the length from P to the closest point; only when the foot is inside is it |α| (with |n̂| = 1, α measures length along the normal).",
    focus: ["P", "p"],
    mode: "distance",
    action: "distance-cases",
    tex: (a) => {
      const c = a?.closest;
      if (!c || !c.closest || c.distance === null) return "d = |\\vec{P} - \\vec{p}_{\\text{closest}}|";
      const where = c.region === "face" ? "\\text{the foot (inside)}" : `\\text{on } ${regionTex(c.region)}`;
      return `\\begin{gathered} \\vec{p}_{\\text{closest}} = ${paint("point", texTuple(c.closest))}\\ ${where} \\\\ d = |${SYM.P} - \\vec{p}_{\\text{closest}}| = ${texNumber(c.distance)} \\end{gathered}`;
    },
  },
];

function regionTex(region: string | null): string {
  if (!region) return "\\text{—}";
  if (region.startsWith("v")) return `\\text{the vertex } \\vec{v}_${region[1]}`;
  return `\\text{the edge } \\vec{v}_${region[1]}\\vec{v}_${region[2]}`;
}

/** A step index clamped into the walkthrough. */
export { clampStep } from "../state/steps";
