// The postMessage bridge to a parent page (when the app runs in an iframe). Sends raytri:ready
// once Python is ready, raytri:result for every new answer of Python's and raytri:answer for
// every answer of the student's to the exercise (read from the store); applies raytri:set and answers
// raytri:get. With origin=… in the hash only that parent origin is heard and posted to; without
// it any parent is heard and results go to "*" (they are not secret). Nothing received is ever
// evaluated: a message is data, validated by messages.ts; a bad one is counted, never thrown.
import { effect } from "@preact/signals-core";
import type { Actions } from "../state/actions";
import type { ExerciseAnswer } from "../state/exercise";
import type { Result } from "../state/result";
import { sameScene } from "../state/scene";
import { NO_PARENT } from "../state/settings";
import type { Store } from "../state/store";
import { answerMessage, parseInbound, resultMessage, type Outbound } from "./messages";

export interface BridgeCounts {
  /** Valid raytri: messages applied. */
  accepted: number;
  /** raytri: messages that were malformed (ignored). */
  rejected: number;
  /** Messages from another window or origin, or not raytri: at all (ignored). */
  ignored: number;
}

export interface Bridge {
  readonly counts: Readonly<BridgeCounts>;
  dispose(): void;
}

export function connectBridge(store: Store, actions: Actions, win: Window = window): Bridge | null {
  if (win.parent === win) return null; // not in a frame: nobody to talk to
  const parent = win.parent;
  const counts: BridgeCounts = { accepted: 0, rejected: 0, ignored: 0 };
  const post = (message: Outbound) => {
    const origin = store.settings.peek().origin;
    if (origin === NO_PARENT) return; // origin=… could not be read: nobody is posted to
    try {
      parent.postMessage(message, origin ?? "*");
    } catch {
      // a structured-clone or origin error must not break the app
    }
  };

  let lastPosted: Result | null = null;
  const postResult = (result: Result | null) => {
    if (!result) return;
    lastPosted = result;
    post(resultMessage(result));
  };

  const onMessage = (event: MessageEvent) => {
    const origin = store.settings.peek().origin;
    if (event.source !== parent || origin === NO_PARENT || (origin !== null && event.origin !== origin)) {
      counts.ignored++;
      return;
    }
    const parsed = parseInbound(event.data);
    if ("ignored" in parsed) {
      if (parsed.ignored === "bad") counts.rejected++;
      else counts.ignored++;
      return;
    }
    counts.accepted++;
    if (parsed.message.type === "raytri:get") return postResult(store.result.peek());
    const next = { ...store.scene.peek(), ...parsed.message.scene };
    // The same scene gives no new answer: answer with the current one.
    if (sameScene(next, store.scene.peek())) postResult(store.result.peek());
    else actions.setScene(parsed.message.scene, "page"); // the page chose the locks: it may move them
  };
  win.addEventListener("message", onMessage);

  let readySent = false;
  // The answer on screen at start (none, or a resumed score without one) was not just given.
  let lastAnswer: ExerciseAnswer | null = store.exercise.peek().last;
  const stops = [
    effect(() => {
      const engine = store.engine.value;
      if (engine.state !== "ready" || readySent) return;
      readySent = true;
      post({ type: "raytri:ready", versions: engine.versions });
    }),
    effect(() => {
      const result = store.result.value;
      if (result && result !== lastPosted) postResult(result);
    }),
    effect(() => {
      const exercise = store.exercise.value;
      if (exercise.last === null || exercise.last === lastAnswer) return;
      lastAnswer = exercise.last;
      const message = answerMessage(exercise, store.settings.peek());
      if (message) post(message);
    }),
  ];

  return {
    counts,
    dispose() {
      win.removeEventListener("message", onMessage);
      for (const stop of stops) stop();
    },
  };
}
