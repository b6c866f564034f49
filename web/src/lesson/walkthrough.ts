// The guided walkthrough panel: one step of the lecture at a time (text, live equation,
// emphasis in the 3D view), Previous/Next buttons, and the global keys →/← and
// PageDown/PageUp (what presentation clickers send). The step lives in the hash (step=N).
import { effect } from "@preact/signals-core";
import { addShortcut } from "../inputs/shortcuts";
import { h, mathSegments, setText } from "../ui/dom";
import type { ColorName } from "../state/palette";
import { TexBlock } from "../ui/katex-block";
import type { Actions } from "../state/actions";
import { lessonKeysEnabled } from "../state/settings";
import type { Store } from "../state/store";
import type { ViewHandle } from "../view";
import { findCase } from "../cases/cases";
import type { FaceOn } from "./camera-tween";
import { introducedAt } from "./reveal";
import { STEPS, clampStep } from "./steps";

/** The colour of a symbol in the text: the same as in the equation and the 3D view. */
const SYMBOL_COLOR: Record<string, ColorName> = { r: "r", e12: "e12", e13: "e13", n: "n", P: "P", p: "point" };

/** The step's sentence with the lecture's symbols in italics and in their quantity's colour. */
function colouredText(text: string): (Node | string)[] {
  return mathSegments(text).map((s) => {
    if ("text" in s) return s.text;
    const name = SYMBOL_COLOR[s.symbol + (s.sub ?? "")];
    const el = h("span", { class: "wt-symbol" }, h("i", {}, s.symbol), ...(s.sub ? [h("sub", {}, s.sub)] : []));
    if (name) el.style.color = `var(--c-${name})`; // the CSS variable follows the theme
    return el;
  });
}

export function mountWalkthrough(
  root: HTMLElement,
  store: Store,
  actions: Actions,
  view: ViewHandle,
  faceOn?: FaceOn,
): () => void {
  const counter = h("span", { class: "wt-counter", "data-testid": "step-counter" });
  const title = h("h3", { class: "wt-title", "data-testid": "step-title" });
  const text = h("p", { class: "wt-text" });
  const tex = new TexBlock("wt-tex");
  tex.el.dataset.testid = "step-tex";
  const prev = h("button", { type: "button", class: "wt-prev", "data-testid": "step-prev" }, "← Previous");
  const next = h("button", { type: "button", class: "wt-next", "data-testid": "step-next" }, "Next →");
  const swap = h(
    "button",
    { type: "button", class: "wt-action", "data-testid": "swap-vertices", hidden: true },
    "Swap v2 and v3 (n flips)",
  );
  const example = (name: string, label: string) => {
    const b = h("button", { type: "button", class: "wt-action", "data-testid": `step-case-${name}` }, label);
    b.addEventListener("click", () => {
      const c = findCase(name);
      if (c) actions.openCase(c, true);
    });
    return b;
  };
  const distanceCases = h(
    "div",
    { class: "wt-actions", hidden: true },
    example("distance-face", "Foot inside"),
    example("distance-edge", "Closest on an edge"),
    example("distance-vertex", "Closest at a vertex"),
  );
  // What this step brings onto the page (the panels appear as the lecture introduces them):
  // one button each, which brings it into sight.
  const news = h("p", { class: "wt-new", "data-testid": "step-new", hidden: true });
  const showNews = (i: number) => {
    const parts = introducedAt(i);
    const settings = store.settings.peek();
    news.hidden = parts.length === 0 || settings.everything || settings.embed;
    news.replaceChildren(
      "New on this step: ",
      ...parts.flatMap((p, k) => {
        const b = h("button", { type: "button", class: "wt-new-part", "data-part": p.part }, `${p.label} ↓`);
        b.addEventListener("click", () => document.querySelector(p.selector)?.scrollIntoView({ block: "nearest" }));
        return k === 0 ? [b] : [" ", b];
      }),
    );
  };
  const dots = h("ol", { class: "wt-dots", "aria-label": "Steps" });
  const dotButtons = STEPS.map((s, i) => {
    const b = h("button", { type: "button", title: s.title, "aria-label": `Step ${i + 1}: ${s.title}` });
    b.addEventListener("click", () => actions.goToStep(i));
    dots.append(h("li", {}, b));
    return b;
  });
  const everything = h("input", { type: "checkbox", "data-testid": "step-show-all" }) as HTMLInputElement;
  everything.addEventListener("change", () => actions.showEverything(everything.checked));
  const everythingLabel = h(
    "label",
    { class: "wt-everything", title: "Show every panel now, not each from the step that introduces it" },
    everything,
    " Show every panel",
  );
  root.replaceChildren(
    h("div", { class: "wt-head" }, counter, title),
    text,
    tex.el,
    news,
    swap,
    distanceCases,
    h("div", { class: "wt-nav" }, prev, dots, next),
    everythingLabel,
  );
  root.dataset.testid = "walkthrough";

  const current = () => store.settings.value.step ?? 0;
  // Upright on a phone the view sticks at the top (lesson.css): a new step's title may be under
  // it, so the panel is brought back to just below the view.
  const stepBy = (delta: number) => {
    actions.goToStep(current() + delta);
    const stage = document.querySelector(".stage");
    const below = stage && getComputedStyle(stage).position === "sticky" ? stage.getBoundingClientRect().bottom : 0;
    if (root.getBoundingClientRect().top < below - 1) root.scrollIntoView({ block: "start" });
  };
  prev.addEventListener("click", () => stepBy(-1));
  next.addEventListener("click", () => stepBy(1));
  swap.addEventListener("click", () => actions.swapV2V3());

  // Global keys (also when the panel has no focus): a presenter's clicker sends PageDown/PageUp.
  const step = (delta: number) => () => {
    const settings = store.settings.peek();
    if (settings.step === null || !lessonKeysEnabled(settings)) return;
    actions.goToStep(current() + delta);
  };
  const removeKeys = [
    addShortcut({ keys: ["ArrowRight", "PageDown"], description: "Next walkthrough step", run: step(1) }),
    addShortcut({ keys: ["ArrowLeft", "PageUp"], description: "Previous walkthrough step", run: step(-1) }),
  ];

  // The face-on step turns the camera once Python's normal is in, and turns it back when left
  // (unless the student already did, with the view's button).
  let turnedByStep = false;
  const stopCamera = effect(() => {
    const n = store.settings.value.step;
    const onStep = n !== null && STEPS[clampStep(n)]!.camera === "face-on";
    const result = store.result.value;
    if (!faceOn) return;
    if (onStep && !turnedByStep && result?.ok) {
      turnedByStep = true;
      void faceOn.look();
    } else if (!onStep && turnedByStep) {
      turnedByStep = false;
      if (faceOn.state() !== "free") void faceOn.back();
    }
  });

  const stopEverything = effect(() => {
    everything.checked = store.settings.value.everything;
    const n = store.settings.value.step;
    if (n !== null) showNews(clampStep(n));
  });

  let lastStep = -1;
  const stop = effect(() => {
    const n = store.settings.value.step;
    document.documentElement.toggleAttribute("data-walkthrough", n !== null);
    if (n === null) {
      view.setFocus([]);
      view.showConstruction?.(false);
      lastStep = -1;
      return;
    }
    const i = clampStep(n);
    const s = STEPS[i]!;
    const result = store.result.value;
    tex.set(s.tex(result?.ok ? result : null));
    if (i === lastStep) return;
    lastStep = i;
    root.dataset.step = String(i);
    setText(counter, `Step ${i + 1} of ${STEPS.length}`);
    setText(title, s.title);
    text.replaceChildren(...colouredText(s.text));
    swap.hidden = s.action !== "swap";
    distanceCases.hidden = s.action !== "distance-cases";
    prev.disabled = i === 0;
    next.disabled = i === STEPS.length - 1;
    dotButtons.forEach((b, j) => b.setAttribute("aria-current", String(j === i)));
    view.setFocus(s.focus);
    view.showConstruction?.(s.build === "p-uv");
  });

  return () => {
    stop();
    stopCamera();
    stopEverything();
    view.showConstruction?.(false);
    for (const remove of removeKeys) remove();
    view.setFocus([]);
    root.replaceChildren();
  };
}
