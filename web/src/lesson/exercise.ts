// "Predict, then check": a random scene with the verdict, the numbers and the crossing hidden;
// the student says hit / miss / no single crossing (and, at the harder level, estimates u and v),
// then Python's answer is revealed with the walkthrough step that explains it. A running score.
import { effect, signal } from "@preact/signals-core";
import type { Actions } from "../state/actions";
import { showNumber } from "../panels/text";
import type { Store } from "../state/store";
import { h, setText } from "../ui/dom";
import type { ViewHandle } from "../view";
import { STEPS } from "./steps";
import { explainingStep, sceneFor, type Guess } from "./exercise-pick";
import { gradeOf } from "../state/exercise";
import { readJson, writeItem } from "../offline/storage";

const GUESSES: { guess: Guess; label: string }[] = [
  { guess: "hit", label: "Hits the triangle" },
  { guess: "miss", label: "Misses it" },
  { guess: "none", label: "No single crossing" },
];
const SAY: Record<Guess, string> = {
  hit: "the ray hits the triangle",
  miss: "the ray misses the triangle",
  none: "there is no single crossing (parallel ray or degenerate triangle)",
};
/** The session's score survives a reload (sessionStorage: this tab only). */
const SCORE_KEY = "raytri:exercise-score";

export { parseScore } from "../state/exercise";

/** An estimate of u or v counts when it is this close. */
const UV_TOLERANCE = 0.15;

export interface Exercise {
  /** Whether an exercise question is on screen (hides the answer elsewhere on the page). */
  readonly active: { value: boolean };
  /** The tab opened: deal a hidden scene at once unless a question is already open. */
  open(): void;
  stop(): void;
  dispose(): void;
}

export function mountExercise(root: HTMLElement, store: Store, actions: Actions, view: ViewHandle): Exercise {
  // A course's grade book keeps its own record: a package launch starts the set afresh.
  const scorm = store.settings.peek().scorm;
  if (!scorm) actions.resumeExercise(readJson("session", SCORE_KEY));
  const active = signal(false);
  const newScene = h("button", { type: "button", class: "ex-new", "data-testid": "exercise-new" }, "New scene");
  const harder = h("input", { type: "checkbox", "data-testid": "exercise-harder" });
  const question = h("p", { class: "ex-question" });
  const uIn = h("input", { type: "number", step: "0.1", "data-testid": "guess-u", "aria-label": "your u" });
  const vIn = h("input", { type: "number", step: "0.1", "data-testid": "guess-v", "aria-label": "your v" });
  const estimates = h("p", { class: "ex-estimates", hidden: true }, "Estimate u ", uIn, " and v ", vIn);
  const buttons = GUESSES.map(({ guess, label }) => {
    const b = h("button", { type: "button", "data-testid": `guess-${guess}`, "data-guess": guess }, label);
    b.addEventListener("click", () => answer(guess));
    return b;
  });
  const answers = h("div", { class: "ex-answers" }, ...buttons);
  const reveal = h("div", {
    class: "ex-reveal",
    "data-testid": "exercise-reveal",
    hidden: true,
    "aria-live": "polite",
  });
  const scoreEl = h("p", { class: "ex-score", "data-testid": "exercise-score", "data-value": "0/0" });
  const setEl = h("p", { class: "ex-set", "data-testid": "exercise-set", hidden: true });
  root.replaceChildren(
    h("p", { class: "muted" }, "Predict, then check: look at the scene, decide, and Python tells you."),
    h("div", { class: "ex-top" }, newScene, h("label", {}, harder, " harder: estimate u and v")),
    question,
    estimates,
    answers,
    reveal,
    scoreEl,
    setEl,
  );
  root.dataset.testid = "exercise";

  const stopScore = effect(() => {
    const { right, asked } = store.exercise.value;
    const grade = gradeOf(store.exercise.value, store.settings.value);
    scoreEl.dataset.value = `${right}/${asked}`;
    setText(scoreEl, `Score this session: ${right} of ${asked}`);
    if (!scorm && asked > 0) writeItem("session", SCORE_KEY, JSON.stringify({ right, asked }));
    setEl.hidden = grade.questions === null;
    setEl.dataset.status = grade.status;
    const mark = `pass mark ${Math.round(grade.pass * 100)} %`;
    setText(
      setEl,
      grade.done
        ? `Set complete: ${right} of ${grade.questions} right, ${grade.status === "passed" ? "passed" : "not passed"} (${mark}).`
        : `Set of ${grade.questions}: ${asked} answered so far (${mark}).`,
    );
    newScene.disabled = grade.done;
  });
  let asking = false;
  // A click before Python has answered the new scene is kept and answered when it has.
  let pending: Guess | null = null;

  function ask(): void {
    pending = null;
    if (gradeOf(store.exercise.peek(), store.settings.peek()).done) return stop();
    const next = sceneFor(store.settings.peek(), store.exercise.peek().asked, Math.random, store.scene.peek());
    if (!actions.dealExercise(next).ok) return; // a page that locks handles: the notice says why
    active.value = true;
    asking = true;
    view.showAnswer(false);
    reveal.hidden = true;
    answers.hidden = false;
    estimates.hidden = !harder.checked;
    uIn.value = vIn.value = "";
    setText(question, "Does the ray P + αr hit the triangle? (Orbit the view to look from the side.)");
  }

  function answer(guess: Guess): void {
    if (!asking) return;
    const result = store.result.peek();
    if (!result?.ok || !store.current.peek()) {
      pending = guess;
      setText(question, "Asking Python…");
      return;
    }
    const gu = uIn.value.trim() === "" ? NaN : Number(uIn.value);
    const gv = vIn.value.trim() === "" ? NaN : Number(vIn.value);
    const estimate = harder.checked && Number.isFinite(gu) && Number.isFinite(gv) ? { u: gu, v: gv } : null;
    // The store judges and counts it; what is shown below is read back from there.
    if (!actions.answerExercise(guess, estimate).ok) return;
    const last = store.exercise.peek().last!;
    pending = null;
    asking = false;
    const x = result.intersect;
    const { expected, right } = last;
    const lines = [`${right ? "Right" : "Not quite"}: Python says ${SAY[expected]}.`];
    if (x.alpha !== null && x.u !== null && x.v !== null) {
      lines.push(`α = ${showNumber(x.alpha)}, u = ${showNumber(x.u)}, v = ${showNumber(x.v)}.`);
      if (harder.checked) {
        if (last.estimate === null) lines.push("You gave no estimate of u and v.");
        else {
          const du = Math.abs(last.estimate.u - x.u);
          const dv = Math.abs(last.estimate.v - x.v);
          const close = du <= UV_TOLERANCE && dv <= UV_TOLERANCE;
          lines.push(
            `Your (u, v) = (${showNumber(last.estimate.u)}, ${showNumber(last.estimate.v)}): ${close ? "close" : "off"}. ` +
              `Off by ${showNumber(du, 2)} in u and ${showNumber(dv, 2)} in v; within ±${UV_TOLERANCE} counts as close.`,
          );
        }
      }
    }
    const step = explainingStep(x);
    const link = h("button", { type: "button", class: "ex-step", "data-testid": "exercise-step" }, STEPS[step]!.title);
    link.addEventListener("click", () => {
      stop();
      actions.goToStep(step);
    });
    reveal.dataset.expected = expected;
    reveal.dataset.right = String(right);
    reveal.replaceChildren(...lines.map((l) => h("p", {}, l)), h("p", {}, "Why: see the step ", link));
    reveal.hidden = false;
    answers.hidden = true;
    view.showAnswer(true);
    active.value = false;
  }

  function stop(): void {
    asking = false;
    pending = null;
    active.value = false;
    view.showAnswer(true);
  }

  newScene.addEventListener("click", ask);
  harder.addEventListener("change", () => (estimates.hidden = !harder.checked || !asking));
  // While a question is open, the page hides the answer (body class, see lesson.css).
  const stopClass = effect(() => {
    document.body.classList.toggle("exercise-asking", active.value);
  });
  const stopPending = effect(() => {
    if (store.current.value && store.result.value?.ok && pending !== null) answer(pending);
  });

  return {
    active,
    open() {
      if (!asking) ask();
    },
    stop,
    dispose() {
      stop();
      stopClass();
      stopPending();
      stopScore();
      root.replaceChildren();
    },
  };
}
