// What Python's raytri.web.solve returns (py/raytri/web.py), typed for the panels.
import type { Scene, Vec3 } from "./scene";

export type Matrix3 = readonly [Vec3, Vec3, Vec3];
export type Boundary = "e12" | "e13" | "e23" | "v1" | "v2" | "v3";
export type Region = "face" | Boundary;

export interface Intersection {
  status: "inside" | "outside" | "parallel" | "degenerate";
  alpha: number | null;
  u: number | null;
  v: number | null;
  matrix: Matrix3;
  rhs: Vec3;
  det: number;
  inverse: Matrix3 | null;
  cond: number | null;
  e12: Vec3;
  e13: Vec3;
  normal: Vec3;
  point: Vec3 | null;
  point_uv: Vec3 | null;
  behind: boolean;
  boundary: Boundary | null;
  /** Python's proven rounding bounds on α, u, v (null when the float solve is not to be trusted). */
  tolerance: Vec3 | null;
  /** Who decided the verdict: the float numbers (clear of every boundary) or exact arithmetic. */
  decided_by?: "float" | "exact";
  /** What the lecture's plain test on the float numbers says, when it disagrees with the exact verdict. */
  float_verdict?: { status: Intersection["status"]; boundary: Boundary | null; behind: boolean } | null;
  /** The exact solution rounded to float, when exact arithmetic decided. */
  exact?: { alpha: number; u: number; v: number } | null;
}

export interface ClosestPoint {
  status: "ok" | "degenerate";
  distance: number | null;
  closest: Vec3 | null;
  foot: Vec3 | null;
  alpha: number | null;
  u: number | null;
  v: number | null;
  region: Region | null;
}

export type SolverAnswer = { ok: true; intersect: Intersection; closest: ClosestPoint } | { ok: false; error: string };

/** Python's answer, tagged with the Scene it answers, so nothing stale is shown as current. */
export type Result = SolverAnswer & {
  scene: Scene;
  /** Time Python spent in the worker, in milliseconds. */
  ms: number;
  /** Which solver answered: the shipped py/raytri, or the student's edit (the Python tab). */
  solver?: "shipped" | "edited";
};

/** The solver engine's life cycle, shown by the loading panel and the `engine` test hook. */
export type EngineState =
  | { state: "loading"; stage: string; progress: number }
  | {
      state: "ready";
      versions: Record<string, string>;
      startMs: number;
      /** Restored from the start-up snapshot (public/pyodide/snapshot.bin) rather than booted. */
      fromSnapshot: boolean;
    }
  | { state: "error"; message: string };
