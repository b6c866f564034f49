// "Solution": α, u, v large; the inside test row by row with ✓/✗; the crossing point
// computed both ways side by side. Hooks: `alpha`, `u`, `v`, `point`, `point_uv`.
import { effect } from "@preact/signals-core";
import type { Store } from "../state/store";
import type { Intersection } from "../state/result";
import type { Vec3 } from "../state/scene";
import { TexBlock } from "../ui/katex-block";
import { texPointAlphaFormula, texPointUVFormula, texPointValue } from "./tex";
import { insideChecks } from "./checks";
import { createGate } from "./gate";
import { hookJson, hookNumber, setValue } from "./hooks";
import { showNumber } from "./text";
import { h, mathText, setText } from "../ui/dom";

type Unknown = "alpha" | "u" | "v";

function pointsAgree(a: Vec3 | null, b: Vec3 | null): string {
  if (!a || !b) return "";
  const gap = Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
  return gap === 0
    ? "Both ways give the same point."
    : `Both ways give the same point (they differ by ${showNumber(gap, 2)}, rounding).`;
}

export function mountSolution(root: HTMLElement, store: Store): () => void {
  const values: Record<Unknown, HTMLElement> = {
    alpha: h("span", { class: "unknown-value", "data-testid": "alpha", "data-value": "" }),
    u: h("span", { class: "unknown-value", "data-testid": "u", "data-value": "" }),
    v: h("span", { class: "unknown-value", "data-testid": "v", "data-value": "" }),
  };
  const unknown = (name: Unknown, label: string) =>
    h("div", { class: "unknown" }, h("span", { class: "unknown-name" }, label, " ="), values[name]);
  const noSolution = h("p", { class: "muted" });
  const checks = h("ul", { class: "checks", "aria-label": "Inside test" });
  const checksBlock = h("div", {}, h("h3", {}, "Inside the triangle iff all three hold"), checks);
  const [fAlpha, fUV, pAlpha, pUV] = [new TexBlock(), new TexBlock(), new TexBlock(), new TexBlock()];
  fAlpha.set(texPointAlphaFormula());
  fUV.set(texPointUVFormula());
  const card = (testid: string, formula: TexBlock, value: TexBlock) =>
    h("div", { class: "point-card", "data-testid": testid, "data-value": "" }, formula.el, value.el);
  const pointEl = card("point", fAlpha, pAlpha);
  const pointUVEl = card("point_uv", fUV, pUV);
  const agree = h("p", { class: "agree" });
  const pointsBlock = h(
    "div",
    { class: "points-block" },
    h("h3", {}, "The crossing point, both ways"),
    h("div", { class: "points" }, pointEl, pointUVEl),
    agree,
  );
  root.replaceChildren(
    h("h2", {}, "Solution", h("span", { class: "updating", "aria-hidden": "true" }, "updating…")),
    h("div", { class: "unknowns" }, unknown("alpha", "α"), unknown("u", "u"), unknown("v", "v")),
    noSolution,
    checksBlock,
    pointsBlock,
  );

  // The two points in TeX are the costly part: during a drag they follow at the gate's pace.
  const gate = createGate(store, () => {
    const result = store.result.peek();
    const x = result?.ok ? result.intersect : null;
    if (!x) return;
    pAlpha.set(texPointValue(x.point));
    pUV.set(texPointValue(x.point_uv));
    setText(agree, pointsAgree(x.point, x.point_uv));
  });

  let lastChecks = "";
  let lastNote: string | null = null;
  const stop = effect(() => {
    const result = store.result.value;
    const x: Intersection | null = result?.ok ? result.intersect : null;
    for (const name of ["alpha", "u", "v"] as const) {
      const value = x ? x[name] : null;
      setValue(values[name], hookNumber(value));
      setText(values[name], showNumber(value));
      values[name].title = value === null ? "" : `${name === "alpha" ? "α" : name} = ${String(value)}`;
    }
    const note =
      result === null
        ? "α, u and v appear when Python answers."
        : !result.ok
          ? "No solution: Python could not solve this scene."
          : x && x.alpha === null
            ? "No solution: the matrix [−r e12 e13] has no inverse, so there is no crossing point."
            : "";
    if (note !== lastNote) noSolution.replaceChildren(...mathText((lastNote = note)));
    noSolution.hidden = note === "";

    const rows = x ? insideChecks(x.u, x.v, x.status) : [];
    const key = JSON.stringify(rows);
    if (key !== lastChecks) {
      lastChecks = key;
      checks.replaceChildren(
        ...rows.map((row) =>
          h(
            "li",
            { class: row.holds ? "pass" : "fail" },
            h("span", { class: "check-rule" }, ...mathText(row.rule)),
            h("span", { class: "check-live" }, ...mathText(row.live), row.byRounding ? " (within rounding)" : ""),
            h("span", { class: "check-mark", "aria-hidden": "true" }, row.holds ? "✓" : "✗"),
            h("span", { class: "sr-only" }, row.holds ? "holds" : "fails"),
          ),
        ),
      );
    }
    checksBlock.hidden = rows.length === 0;

    setValue(pointEl, hookJson(x?.point));
    setValue(pointUVEl, hookJson(x?.point_uv));
    pointsBlock.hidden = !x || (x.point === null && x.point_uv === null);
    gate.request();
  });
  return () => {
    stop();
    gate.dispose();
    root.replaceChildren();
  };
}
