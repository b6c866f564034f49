// A course's grade book: when the lab is launched from its SCORM package (scorm=1, which the
// package's manifest puts in the launch link), the exercise's score and status go to the LMS's
// SCORM API (window.API for 1.2, API_1484_11 for 2004, found in a parent frame by the wrapper).
// It only reads the store; without an LMS the page works the same and says it is not reporting.
import { effect } from "@preact/signals-core";
import { scorm } from "@gamestdio/scorm";
import type { Actions } from "../state/actions";
import { gradeOf, type Grade } from "../state/exercise";
import type { Store } from "../state/store";
import { setText } from "../ui/dom";

export type ScormVersion = "1.2" | "2004";

/** The data model values for a grade, in the order they are set. */
export function scormValues(grade: Grade, version: ScormVersion): [string, string][] {
  const raw = String(grade.raw);
  const kept = JSON.stringify({ right: grade.right, asked: grade.asked });
  if (version === "1.2")
    return [
      ["cmi.core.score.min", "0"],
      ["cmi.core.score.max", "100"],
      ["cmi.core.score.raw", raw],
      ["cmi.core.lesson_status", grade.status],
      ["cmi.suspend_data", kept],
    ];
  return [
    ["cmi.score.min", "0"],
    ["cmi.score.max", "100"],
    ["cmi.score.raw", raw],
    ["cmi.score.scaled", String(Math.round(grade.raw * 100) / 10000)],
    ["cmi.completion_status", grade.done ? "completed" : "incomplete"],
    ["cmi.success_status", grade.done ? grade.status : "unknown"],
    ["cmi.suspend_data", kept],
  ];
}

export const REPORTING = "Reporting to your course";
export const NOT_FOUND = "Not reporting: no course grade book found";
export const REFUSED = "Not reporting: the course grade book did not accept the score";

export interface GradeBook {
  readonly reporting: boolean;
  dispose(): void;
}

export function connectGradeBook(line: HTMLElement, store: Store, actions: Actions, win: Window = window): GradeBook {
  scorm.isDebugActive = false;
  let reporting = false;
  try {
    // The wrapper reads window.API up the frames; a parent on another origin throws there.
    reporting = scorm.initialize();
  } catch {
    reporting = false;
  }
  const version: ScormVersion = scorm.version === "2004" ? "2004" : "1.2";
  const show = (text: string, state: string) => {
    setText(line, text);
    line.dataset.state = state;
    line.hidden = false;
  };
  if (!reporting) {
    show(NOT_FOUND, "not-reporting");
    return { reporting, dispose: () => undefined };
  }
  show(REPORTING, "reporting");
  line.dataset.version = version;
  // A relaunch of the same attempt comes back to its score (the LMS keeps suspend_data).
  try {
    const kept = scorm.get("cmi.suspend_data");
    if (kept) actions.resumeExercise(JSON.parse(kept));
  } catch {
    // not ours, or not JSON: the set starts afresh
  }

  let sent = "";
  const stop = effect(() => {
    const grade = gradeOf(store.exercise.value, store.settings.value);
    if (grade.asked === 0) return;
    const values = scormValues(grade, version);
    const key = JSON.stringify(values);
    if (key === sent) return;
    sent = key;
    const ok = values.every(([name, value]) => safely(() => scorm.set(name, value))) && safely(() => scorm.commit());
    if (ok) show(REPORTING, "reporting");
    else show(REFUSED, "refused");
  });
  let finished = false;
  const finish = () => {
    if (finished) return;
    finished = true;
    safely(() => scorm.terminate());
  };
  win.addEventListener("pagehide", finish);
  return {
    reporting,
    dispose() {
      stop();
      win.removeEventListener("pagehide", finish);
      finish();
    },
  };
}

function safely(call: () => boolean): boolean {
  try {
    return call() === true;
  } catch {
    return false;
  }
}
