// The lecture on the page (issue 3): the walkthrough, the cases gallery, the live Python
// source, the exercise (in tabs), the (u, v) inset, distance mode and the face-on camera.
import "./lesson.css";
import type { SolverClient } from "../solver/client";
import type { Store } from "../state/store";
import type { ViewHandle } from "../view";
import { mountFaceOn } from "./camera-tween";
import { mountDistancePanel } from "./distance-panel";
import { mountExercise } from "./exercise";
import { mountGallery } from "./gallery";
import { mountModeSwitch } from "./mode-switch";
import { mountPythonTab, type PythonTab } from "../python/python-tab";
import { mountTabs } from "./tabs";
import { mountUvInset } from "./uv-inset";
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

export function mountLesson(store: Store, view: ViewHandle, solver: SolverClient, els: LessonElements): Lesson {
  const python = mountPythonTab(store, solver, els.python);
  const exercise = mountExercise(store, els.exercise, view);
  const disposers = [
    mountWalkthrough(store, els.walkthrough, view),
    mountGallery(store, els.gallery),
    () => python.dispose(),
    () => exercise.dispose(),
    mountUvInset(store, els.uvInset),
    mountDistancePanel(store, els.distance),
    mountModeSwitch(store, els.modeSwitch),
    mountFaceOn(store, view, els.stage),
  ];
  disposers.push(
    mountTabs(store, els.tabs, {
      panels: { walkthrough: els.walkthrough, gallery: els.gallery, python: els.python, exercise: els.exercise },
      onOpen: (name) => name === "python" && python.open(),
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
