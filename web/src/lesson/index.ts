// The lecture on the page: the walkthrough, the cases gallery, the live Python
// source, the exercise (in tabs), the (u, v) inset, distance mode and the face-on camera.
import "./lesson.css";
import type { SolverClient } from "../solver/client";
import type { Actions } from "../state/actions";
import type { Store } from "../state/store";
import type { ViewHandle } from "../view";
import { mountFaceOn } from "./camera-tween";
import { mountDistancePanel } from "../panels/distance-panel";
import { mountExercise } from "./exercise";
import { mountGallery } from "./gallery";
import { mountModeSwitch } from "./mode-switch";
import { mountPythonTab, type PythonTab } from "../python/python-tab";
import { mountTabs } from "./tabs";
import { mountUvInset } from "../panels/uv-inset";
import { mountWalkthrough } from "./walkthrough";

export interface LessonElements {
  tabs: HTMLElement;
  walkthrough: HTMLElement;
  gallery: HTMLElement;
  python: HTMLElement;
  exercise: HTMLElement;
  uvInset: HTMLElement;
  distance: HTMLElement;
  /** Where the mode switch goes (the top bar). */
  modeSwitch: HTMLElement;
  /** The 3D view's container, for the "Look straight on" button. */
  stage: HTMLElement;
}

export interface Lesson {
  /** The Python tab (its files() is a test hook). */
  python: PythonTab;
  dispose(): void;
}

export function mountLesson(
  els: LessonElements,
  store: Store,
  actions: Actions,
  view: ViewHandle,
  solver: SolverClient,
): Lesson {
  const python = mountPythonTab(els.python, store, solver);
  const exercise = mountExercise(els.exercise, store, actions, view);
  const faceOn = mountFaceOn(els.stage, store, view);
  const disposers = [
    () => faceOn.dispose(),
    mountWalkthrough(els.walkthrough, store, actions, view, faceOn),
    mountGallery(els.gallery, store, actions),
    () => python.dispose(),
    () => exercise.dispose(),
    mountUvInset(els.uvInset, store, actions),
    mountDistancePanel(els.distance, store),
    mountModeSwitch(els.modeSwitch, store, actions),
  ];
  disposers.push(
    mountTabs(els.tabs, store, actions, {
      panels: { walkthrough: els.walkthrough, gallery: els.gallery, python: els.python, exercise: els.exercise },
      onOpen: (name) => {
        if (name === "python") python.open();
        if (name === "exercise") exercise.open();
      },
      onClose: (name) => name === "exercise" && exercise.stop(),
    }),
  );
  return {
    python,
    dispose() {
      for (const dispose of disposers.reverse()) dispose();
    },
  };
}
