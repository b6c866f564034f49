// "The system": the lecture's [−r e12 e13][α u v]ᵀ = P − v1, then with Python's numbers,
// the inverse with det and condition number, and the solution. Hooks: `matrix`, `inverse`.
import { effect, signal, type ReadonlySignal } from "@preact/signals-core";
import type { Store } from "../state/store";
import type { Result } from "../state/result";
import { TexBlock } from "../ui/katex-block";
import {
  texDeterminant,
  texEdges,
  texInverse,
  texNumericSystem,
  texRearranged,
  texSolution,
  texSolutionSymbolic,
  texSymbolicSystem,
} from "./tex";
import { hookJson, setValue } from "./hooks";
import { createGate } from "./gate";
import { h, setText } from "../ui/dom";

export interface EquationPanel {
  /** The answer the panel shows right now (it may trail store.result by one gate interval). */
  shown: ReadonlySignal<Result | null>;
  dispose(): void;
}

const step = (title: string, ...children: Node[]) => h("div", { class: "eq-step" }, h("h3", {}, title), ...children);

export function mountEquation(root: HTMLElement, store: Store): EquationPanel {
  const block = () => new TexBlock();
  const [rearranged, symbolic, edges, numeric, inverse, det, solutionSymbolic, solution] = Array.from(
    { length: 8 },
    block,
  ) as [TexBlock, TexBlock, TexBlock, TexBlock, TexBlock, TexBlock, TexBlock, TexBlock];
  rearranged.set(texRearranged());
  symbolic.set(texSymbolicSystem());
  solutionSymbolic.set(texSolutionSymbolic());

  const waiting = h("p", { class: "muted" });
  const matrixHook = step("With the numbers", numeric.el);
  Object.assign(matrixHook.dataset, { testid: "matrix", value: "" });
  const kappa = h(
    "p",
    { class: "eq-note muted" },
    "κ: how much the rounding of the inputs can grow in α, u, v (near 1: safe; huge: the ray is nearly parallel).",
  );
  const inverseHook = step("The inverse", inverse.el, det.el, kappa);
  Object.assign(inverseHook.dataset, { testid: "inverse", value: "", part: "inverse" });
  const solutionStep = step("The solution", solutionSymbolic.el, solution.el);
  solutionStep.dataset.part = "inverse"; // the walkthrough shows both from its inverse step (lesson/reveal.ts)
  const numbers = h(
    "div",
    { class: "eq-numbers" },
    step("Edges and normal", edges.el),
    matrixHook,
    inverseHook,
    solutionStep,
  );
  root.replaceChildren(
    h("h2", {}, "The system", h("span", { class: "updating", "aria-hidden": "true" }, "updating…")),
    h("p", { class: "eq-lead" }, "Set the ray’s point p(α) equal to the plane’s point p(u, v); unknowns to the left:"),
    rearranged.el,
    h("p", { class: "eq-lead" }, "In matrix form, one 3 × 3 linear system:"),
    symbolic.el,
    waiting,
    numbers,
  );

  const shown = signal<Result | null>(null);
  const render = () => {
    const result = store.result.peek();
    const x = result?.ok ? result.intersect : null;
    setText(
      waiting,
      result === null
        ? "The numbers appear when Python answers."
        : x === null
          ? "No numbers: Python could not solve this scene."
          : "",
    );
    waiting.hidden = x !== null;
    numbers.hidden = x === null;
    setValue(matrixHook, hookJson(x?.matrix));
    setValue(inverseHook, hookJson(x?.inverse));
    if (x) {
      edges.set(texEdges(x));
      numeric.set(texNumericSystem(x));
      inverse.set(texInverse(x));
      det.set(texDeterminant(x));
      solution.set(texSolution(x));
    }
    shown.value = result;
  };
  const gate = createGate(store, render);
  const stop = effect(() => {
    void store.result.value;
    gate.request();
  });
  return {
    shown,
    dispose() {
      stop();
      gate.dispose();
      root.replaceChildren();
    },
  };
}
