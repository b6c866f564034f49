// The verdict in words: what the big line says and why. Pure, so it is unit-tested.
import type { Boundary, EngineState, Result } from "../state/result";
import { failures, insideChecks } from "./checks";
import { showNumber } from "./text";

export type VerdictStatus = "" | "inside" | "outside" | "parallel" | "degenerate" | "error";
export type VerdictTone = "waiting" | "inside" | "outside" | "none" | "error";

export interface VerdictView {
  /** Python's status; "" before the first answer, "error" when Python failed. */
  status: VerdictStatus;
  tone: VerdictTone;
  headline: string;
  /** The reasons, one sentence each (plain text, shown with textContent). */
  details: string[];
  boundary: Boundary | "";
  behind: boolean;
  /** A short sentence for screen readers (verdict.ts adds α, u, v; its announcer throttles). */
  announce: string;
}

export const PARALLEL_TEXT =
  "The ray is parallel to the triangle's plane: r · n = 0, so the matrix [−r e12 e13] has no inverse (det = 0). The ray never crosses the plane (or lies in it).";
export const DEGENERATE_TEXT =
  "The triangle is degenerate: its vertices are collinear (or coincide), so n = e12 × e13 = 0 and there is no plane to cross.";

/** Where on the boundary, in the lecture's terms (p = v1 + u e12 + v e13). */
const BOUNDARY_TEXT: Record<Boundary, string> = {
  e12: "on edge e12 (v = 0)",
  e13: "on edge e13 (u = 0)",
  e23: "on edge e23 (u + v = 1)",
  v1: "at vertex v1 (u = 0, v = 0)",
  v2: "at vertex v2 (u = 1, v = 0)",
  v3: "at vertex v3 (u = 0, v = 1)",
};

export const boundaryText = (b: Boundary): string => BOUNDARY_TEXT[b];

const insideNote = (b: Boundary | null): string => (b ? boundaryText(b) : "0 ≤ u ≤ 1, 0 ≤ v ≤ 1, u + v ≤ 1");

const base = { boundary: "" as const, behind: false };

export function describeVerdict(result: Result | null, engine?: EngineState): VerdictView {
  if (result === null) {
    const failed = engine?.state === "error";
    return {
      ...base,
      status: "",
      tone: "waiting",
      headline: "Waiting for Python…",
      details: failed ? ["Python did not start, so there is no answer yet (see the top bar)."] : [],
      announce: failed ? "Python did not start." : "",
    };
  }
  if (!result.ok) {
    return {
      ...base,
      status: "error",
      tone: "error",
      headline: "Python could not solve this scene",
      details: [result.error],
      announce: "Python could not solve this scene.",
    };
  }
  const x = result.intersect;
  const boundary = x.boundary ?? "";
  const behind = x.behind;
  if (x.status === "parallel")
    return {
      status: "parallel",
      tone: "none",
      headline: "Parallel: no crossing",
      details: [PARALLEL_TEXT],
      boundary,
      behind,
      announce: "No crossing: the ray is parallel to the triangle's plane.",
    };
  if (x.status === "degenerate")
    return {
      status: "degenerate",
      tone: "none",
      headline: "Degenerate: no plane",
      details: [DEGENERATE_TEXT],
      boundary,
      behind,
      announce: "The triangle is degenerate: there is no plane.",
    };

  const details: string[] = [];
  const spoken: string[] = [];
  // α = 0 within Python's rounding bound: P itself lies on the plane (behind is false then).
  const tolAlpha = x.tolerance?.[0] ?? 0;
  const atP = !behind && x.alpha !== null && Math.abs(x.alpha) <= tolAlpha;
  // A crossing behind P is a miss whatever u and v say: the ray (α ≥ 0) never gets there.
  const miss = behind || x.status !== "inside";
  if (x.status === "inside" && behind) {
    details.push("The line through P would cross inside: u, v pass (" + insideNote(x.boundary) + ").");
    details.push(`The plane is crossed behind the ray's origin P: α = ${showNumber(x.alpha)}.`);
  } else if (x.status === "inside") {
    if (x.boundary) {
      details.push(boundaryText(x.boundary));
      spoken.push(x.boundary.startsWith("v") ? `at vertex ${x.boundary}` : `on edge ${x.boundary}`);
    } else details.push("0 ≤ u ≤ 1, 0 ≤ v ≤ 1 and u + v ≤ 1 all hold.");
  } else {
    const failing = failures(insideChecks(x.u, x.v, x.status));
    details.push(...failing.map((f) => f.detail));
    spoken.push(...failing.map((f) => f.test.replace("<", "is less than").replace(">", "is greater than")));
    if (failing.length === 0) details.push("(u, v) lies outside the triangle.");
    if (x.boundary) details.push(boundaryText(x.boundary));
  }
  if (x.status !== "inside" && behind) {
    details.push(`The plane is crossed behind the ray's origin (α < 0): α = ${showNumber(x.alpha)}.`);
    spoken.push("crossed behind the ray's origin");
  } else if (atP) {
    details.push(
      x.status === "inside"
        ? "α = 0: the ray starts on the triangle, so P itself is the crossing."
        : "α = 0: P lies on the triangle's plane, outside the triangle.",
    );
  } else if (x.alpha !== null && !behind) details.push(`The ray reaches the plane at α = ${showNumber(x.alpha)}.`);

  let headline: string;
  if (x.status === "inside" && behind) {
    headline = "Miss: the triangle is behind P, α < 0";
    spoken.push("the line through P would cross inside");
  } else if (x.status === "inside" && atP) headline = "On the triangle: P lies on it, α = 0";
  else headline = x.status === "inside" ? "Inside the triangle" : "Outside the triangle";
  return {
    status: x.status,
    tone: miss ? "outside" : "inside",
    headline,
    details,
    boundary,
    behind,
    announce: [headline, ...spoken].join(", ") + ".",
  };
}
