// The lecture's inside test, 0 ≤ u ≤ 1, 0 ≤ v ≤ 1, u + v ≤ 1, one row per inequality
// with the live value. Pure, so it is unit-tested.
import { showNumber } from "./text";

export interface Failure {
  /** The inequality that is violated, e.g. "u < 0" or "u + v > 1". */
  test: string;
  /** The same with its number, e.g. "u < 0 (u = −0.25)". */
  detail: string;
}

export interface Check {
  id: "u" | "v" | "sum";
  /** The inequality as the lecture writes it. */
  rule: string;
  /** The same inequality with the live numbers, e.g. "0 ≤ 0.3 ≤ 1" or "u = −0.25 < 0". */
  live: string;
  holds: boolean;
  /** Python counted it as holding although the numbers miss by rounding (status "inside"). */
  byRounding: boolean;
  /** What fails; null when it holds. */
  failure: Failure | null;
}

function between(id: "u" | "v", x: number): Check {
  const rule = `0 ≤ ${id} ≤ 1`;
  const shown = `${id} = ${showNumber(x)}`;
  const fail = (test: string): Check => ({
    id,
    rule,
    live: `${shown} ${test.slice(2)}`,
    holds: false,
    byRounding: false,
    failure: { test, detail: `${test} (${shown})` },
  });
  if (x < 0) return fail(`${id} < 0`);
  if (x > 1) return fail(`${id} > 1`);
  return { id, rule, live: `0 ≤ ${showNumber(x)} ≤ 1`, holds: true, byRounding: false, failure: null };
}

function sum(u: number, v: number): Check {
  const s = u + v;
  const live = `${showNumber(u)} + ${showNumber(v)} = ${showNumber(s)}`;
  const rule = "u + v ≤ 1";
  return s > 1
    ? {
        id: "sum",
        rule,
        live: `${live} > 1`,
        holds: false,
        byRounding: false,
        failure: { test: "u + v > 1", detail: `u + v > 1 (u + v = ${showNumber(s)})` },
      }
    : { id: "sum", rule, live: `${live} ≤ 1`, holds: true, byRounding: false, failure: null };
}

/**
 * The three rows for Python's (u, v); [] when there is no (u, v) (parallel, degenerate).
 * If Python says "inside" but a row misses by rounding, the row is shown as holding.
 */
export function insideChecks(u: number | null, v: number | null, status?: string): Check[] {
  if (u === null || v === null) return [];
  const rows = [between("u", u), between("v", v), sum(u, v)];
  return status === "inside"
    ? rows.map((row) => (row.holds ? row : { ...row, holds: true, byRounding: true, failure: null }))
    : rows;
}

/** Everything that fails, in the lecture's order. */
export const failures = (checks: readonly Check[]): Failure[] => checks.flatMap((c) => (c.failure ? [c.failure] : []));
