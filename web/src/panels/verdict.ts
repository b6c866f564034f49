// The big verdict: inside / outside / parallel / degenerate, and why, readable from the back
// of a lecture hall. Carries the `verdict` test hook.
import { effect } from "@preact/signals-core";
import type { Store } from "../state/store";
import type { Result } from "../state/result";
import { formatNumber } from "../state/format";
import { describeVerdict, type VerdictTone } from "./describe";
import { createAnnouncer } from "./announce";
import { h, mathText, setText } from "../ui/dom";

const ICON: Record<VerdictTone, string> = { waiting: "…", inside: "✓", outside: "✗", none: "∅", error: "!" };

function spokenNumbers(result: Result | null): string {
  if (!result?.ok || result.intersect.alpha === null) return "";
  const { alpha, u, v } = result.intersect;
  return ` α = ${formatNumber(alpha, 3)}, u = ${formatNumber(u, 3)}, v = ${formatNumber(v, 3)}.`;
}

export function mountVerdict(root: HTMLElement, store: Store): () => void {
  const icon = h("span", { class: "verdict-icon", "aria-hidden": "true" });
  const headline = h("span", { class: "verdict-headline" });
  const details = h("ul", { class: "verdict-details" });
  const verdict = h(
    "div",
    { class: "verdict", "data-testid": "verdict", "data-value": "", "data-boundary": "", "data-behind": "false" },
    h("p", { class: "verdict-line" }, icon, headline),
    details,
  );
  const edited = h(
    "p",
    { class: "verdict-solver", "data-testid": "verdict-solver", hidden: true },
    "Answered by your edited solver (the Python tab), not the shipped one.",
  );
  const live = h("div", { class: "sr-only" });
  root.replaceChildren(
    h("h2", {}, "Verdict", h("span", { class: "updating", "aria-hidden": "true" }, "updating…")),
    verdict,
    edited,
    live,
  );
  const announcer = createAnnouncer(live);

  let lastDetails = "";
  const stop = effect(() => {
    const result = store.result.value;
    const view = describeVerdict(result, store.engine.value);
    verdict.dataset.value = view.status;
    verdict.dataset.boundary = view.boundary;
    verdict.dataset.behind = String(view.behind);
    verdict.dataset.scene = result ? JSON.stringify(result.scene) : "";
    verdict.dataset.tone = view.tone;
    verdict.dataset.solver = result?.solver ?? "shipped";
    edited.hidden = result?.solver !== "edited";
    setText(icon, ICON[view.tone]);
    setText(headline, view.headline);
    const joined = view.details.join("\n");
    if (joined !== lastDetails) {
      lastDetails = joined;
      details.replaceChildren(...view.details.map((d) => h("li", {}, ...(view.tone === "error" ? [d] : mathText(d)))));
    }
    // The numbers too (the issue: verdict and α, u, v spoken when they change); the announcer
    // throttles, so a drag is read out at most once a second.
    if (view.announce) announcer.say(view.announce + spokenNumbers(result));
  });
  return () => {
    stop();
    announcer.dispose();
    root.replaceChildren();
  };
}
