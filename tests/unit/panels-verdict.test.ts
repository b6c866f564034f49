import { describe, expect, it } from "vitest";
import { answerWith } from "./fixtures";
import { DEFAULT_SCENE } from "../../web/src/state/scene";
import { DEGENERATE_TEXT, PARALLEL_TEXT, describeVerdict } from "../../web/src/panels/describe";
import { failures, insideChecks } from "../../web/src/panels/checks";

const answer = answerWith;

describe("insideChecks", () => {
  it("shows each inequality with the live value and whether it holds", () => {
    const rows = insideChecks(0.3, 0.2, "inside");
    expect(rows.map((r) => [r.rule, r.live, r.holds])).toEqual([
      ["0 ≤ u ≤ 1", "0 ≤ 0.3 ≤ 1", true],
      ["0 ≤ v ≤ 1", "0 ≤ 0.2 ≤ 1", true],
      ["u + v ≤ 1", "0.3 + 0.2 = 0.5 ≤ 1", true],
    ]);
  });

  it("names each failing inequality with its number (true minus signs)", () => {
    const rows = insideChecks(-0.25, 1.5, "outside");
    expect(rows.map((r) => r.live)).toEqual(["u = −0.25 < 0", "v = 1.5 > 1", "−0.25 + 1.5 = 1.25 > 1"]);
    expect(failures(rows).map((f) => f.test)).toEqual(["u < 0", "v > 1", "u + v > 1"]);
    expect(failures(rows)[0]?.detail).toBe("u < 0 (u = −0.25)");
    expect(failures(rows)[2]?.detail).toBe("u + v > 1 (u + v = 1.25)");
  });

  it("trusts Python's 'inside' when a value misses only by rounding", () => {
    const rows = insideChecks(-1e-17, 0.5, "inside");
    expect(rows[0]).toMatchObject({ holds: true, byRounding: true, failure: null });
    expect(rows[1]).toMatchObject({ holds: true, byRounding: false });
  });

  it("has no rows without (u, v)", () => {
    expect(insideChecks(null, null, "parallel")).toEqual([]);
  });
});

describe("describeVerdict", () => {
  it("waits for Python before the first answer, and says when Python did not start", () => {
    expect(describeVerdict(null)).toMatchObject({ status: "", headline: "Waiting for Python…", details: [] });
    const failed = describeVerdict(null, { state: "error", message: "boom" });
    expect(failed.headline).toBe("Waiting for Python…");
    expect(failed.details[0]).toMatch(/did not start/);
  });

  it("shows Python's error message as given", () => {
    const v = describeVerdict({ ok: false, error: "ValueError: <b>x</b>", scene: DEFAULT_SCENE, ms: 0 });
    expect(v).toMatchObject({ status: "error", tone: "error", details: ["ValueError: <b>x</b>"] });
  });

  it("says inside, and where on the boundary", () => {
    const clean = describeVerdict(answer({}));
    expect(clean).toMatchObject({ status: "inside", headline: "Inside the triangle", boundary: "", behind: false });
    expect(clean.details).toContain("The ray reaches the plane at α = 1.5.");
    const vertex = describeVerdict(answer({ u: 0, v: 0, boundary: "v1" }));
    expect(vertex.boundary).toBe("v1");
    expect(vertex.details[0]).toBe("at vertex v1 (u = 0, v = 0)");
    expect(vertex.announce).toBe("Inside the triangle, at vertex v1.");
    expect(describeVerdict(answer({ u: 0.5, v: 0.5, boundary: "e23" })).details[0]).toBe("on edge e23 (u + v = 1)");
  });

  it("says outside with each failing test, and behind the origin", () => {
    const v = describeVerdict(answer({ status: "outside", alpha: -1, u: -0.25, v: 0.25, behind: true }));
    expect(v).toMatchObject({ status: "outside", tone: "outside", headline: "Outside the triangle", behind: true });
    expect(v.details).toEqual(["u < 0 (u = −0.25)", "The plane is crossed behind the ray's origin (α < 0): α = −1."]);
    expect(v.announce).toBe("Outside the triangle, u is less than 0, crossed behind the ray's origin.");
    const both = describeVerdict(answer({ status: "outside", u: 0.8, v: 0.7 }));
    expect(both.details[0]).toBe("u + v > 1 (u + v = 1.5)");
  });

  it("says a crossing behind P is a miss first, in the miss tone, with u, v as a side note", () => {
    const v = describeVerdict(answer({ status: "inside", alpha: -1, behind: true }));
    expect(v).toMatchObject({ status: "inside", tone: "outside", behind: true });
    expect(v.headline).toBe("Miss: the triangle is behind P, α < 0");
    expect(v.details[0]).toMatch(/^The line through P would cross inside: u, v pass/);
    expect(v.details[1]).toBe("The plane is crossed behind the ray's origin P: α = −1.");
    expect(v.announce).toMatch(/^Miss: the triangle is behind P/);
  });

  it("gives α = 0 (P on the triangle) its own words", () => {
    const on = describeVerdict(answer({ status: "inside", alpha: 0, behind: false, tolerance: [1e-15, 1e-15, 1e-15] }));
    expect(on).toMatchObject({ tone: "inside", headline: "On the triangle: P lies on it, α = 0" });
    expect(on.details).toContain("α = 0: the ray starts on the triangle, so P itself is the crossing.");
    const off = describeVerdict(
      answer({ status: "outside", alpha: 1e-17, u: -1, v: 0.5, tolerance: [1e-15, 1e-15, 1e-15] }),
    );
    expect(off).toMatchObject({ tone: "outside", headline: "Outside the triangle" });
    expect(off.details).toContain("α = 0: P lies on the triangle's plane, outside the triangle.");
  });

  it("explains parallel and degenerate in plain words", () => {
    const none = { alpha: null, u: null, v: null, point: null, point_uv: null };
    const p = describeVerdict(answer({ status: "parallel", ...none }));
    expect(p).toMatchObject({ status: "parallel", tone: "none", details: [PARALLEL_TEXT] });
    expect(PARALLEL_TEXT).toContain("r · n = 0");
    const d = describeVerdict(answer({ status: "degenerate", ...none }));
    expect(d).toMatchObject({ status: "degenerate", details: [DEGENERATE_TEXT] });
    expect(DEGENERATE_TEXT).toContain("n = e12 × e13 = 0");
  });
});
