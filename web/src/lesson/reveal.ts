// While the walkthrough is open, the panels appear as the lecture introduces them: the (u, v)
// plane with the barycentric coordinates, the system with the matrix form, the inverse and the
// solution with the inverse, the verdict with the inside test, the distance with its first step.
// "Show everything" (settings.everything) shows them all; outside the walkthrough, or in an
// embedded page (whose panels the course chose), nothing is held back. A generated stylesheet,
// like embed/panels.ts, so no panel's own `hidden` is fought over.
import { effect } from "@preact/signals-core";
import type { Settings } from "../state/settings";
import { clampStep, stepIndex, type StepId } from "../state/steps";
import type { Store } from "../state/store";

/** What each step brings in: a part of the page and the step that introduces it. */
export const INTRODUCED: readonly { part: string; label: string; selector: string; at: StepId }[] = [
  { part: "uv-inset", label: "The (u, v) plane", selector: '[data-panel="uv-inset"]', at: "barycentric" },
  { part: "equation", label: "The system", selector: '[data-panel="equation"]', at: "matrix" },
  {
    part: "inverse",
    label: "The inverse",
    selector: '[data-panel="equation"] [data-part="inverse"]',
    at: "inverse",
  },
  { part: "solution", label: "Solution", selector: '[data-panel="solution"]', at: "inverse" },
  { part: "verdict", label: "Verdict", selector: '[data-panel="verdict"]', at: "inside" },
  { part: "distance", label: "Distance", selector: '[data-panel="distance"]', at: "distance-1" },
];

/** The parts a step brings in (shown to the student as "New on this step"). */
export const introducedAt = (step: number): typeof INTRODUCED =>
  INTRODUCED.filter((p) => stepIndex(p.at) === clampStep(step));

/** The parts not introduced yet at the settings' step (none outside the walkthrough). */
export function heldBack(settings: Pick<Settings, "step" | "everything" | "embed">): string[] {
  if (settings.step === null || settings.everything || settings.embed) return [];
  const step = clampStep(settings.step);
  return INTRODUCED.filter((p) => stepIndex(p.at) > step).map((p) => p.part);
}

export function revealCss(parts: readonly string[]): string {
  const selectors = INTRODUCED.filter((p) => parts.includes(p.part)).map((p) => p.selector);
  return selectors.length ? `${selectors.join(",")}{display:none!important}` : "";
}

export function mountReveal(store: Store): () => void {
  const style = document.createElement("style");
  style.dataset.owner = "reveal";
  document.head.append(style);
  const stop = effect(() => {
    const parts = heldBack(store.settings.value);
    style.textContent = revealCss(parts);
    document.documentElement.dataset.heldBack = parts.join(" ");
  });
  return () => {
    stop();
    style.remove();
    delete document.documentElement.dataset.heldBack;
  };
}
