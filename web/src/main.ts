// Wiring only: one app (store + actions), and the modules that read the store and call actions.
import "./style.css";
import { createApp } from "./state/actions";
import { parseHash } from "./state/hash";
import { connectSolver } from "./solver";
import { connectSolid } from "./solver/solid";
import type { SolverClient } from "./solver/client";
import { mountCoordinates } from "./inputs/coordinates";
import { syncHash } from "./inputs/hash-sync";
import { mountNotices } from "./panels/notices";
import { mergeQueryIntoHash } from "./embed/params";
import { connectBridge } from "./embed/bridge";
import { mountPanelChoice } from "./embed/panels";
import { mountReveal } from "./lesson/reveal";
import { mountTheme } from "./theme";
import { registerPresenterKeys } from "./present/presenter";
import { registerUndoKeys } from "./inputs/undo-keys";
import { registerOffline } from "./offline/register";
import { keepScrollersFocusable } from "./a11y/scrollers";
import { mountWelcome } from "./lesson/welcome";
import { hooksWanted, installHooks, type Hooks } from "./debug/hooks";
import { webglAvailable } from "./view/webgl";
import type { ViewHandle } from "./view";
import { afterNextPaint, yieldToInput } from "./ui/yield";

// For public/startup-check.js: the module runs (it warns when a sandbox refuses it).
document.documentElement.setAttribute("data-app-started", "");

// ?embed=1 (and any other setting) in the query counts as if it were in the hash.
const merged = mergeQueryIntoHash(location.search, location.hash);
if (merged !== location.hash) history.replaceState(history.state, "", merged);
const app = createApp(parseHash(location.hash));
const { store, actions } = app;
const byId = (id: string) => document.getElementById(id)!;
let solver: SolverClient | null = null;
const hooks: Hooks | null = hooksWanted() ? installHooks(app, () => solver) : null;
const theme = mountTheme(store);
mountPanelChoice(store);
mountReveal(store);

// Python first: the worker starts before three.js and KaTeX (separate chunks) are even
// downloaded, so the runtime loads while the rest of the page is parsed.
solver = connectSolver(store, actions, hooks ? { onWorker: hooks.onWorker, memoryHook: true } : {});
// Without WebGL three.js is not even downloaded: the flat SVG drawing takes the view's place.
const webgl = webglAvailable();
const viewChunk = webgl ? import("./view") : null;
const panelsChunk = import("./panels");
const lessonChunk = import("./lesson");
const solidChunk = import("./lesson/solid-panel");
const solid = connectSolid(store, actions, solver);
const toolbarChunk = import("./toolbar/toolbar");
mountCoordinates(byId("handles-panel"), store, actions);
mountNotices(byId("notices"), store, actions);
syncHash(store, actions);
registerPresenterKeys(store, actions);
registerUndoKeys(actions);
const embed = connectBridge(store, actions);
// Launched from the SCORM package: the score goes to the course's grade book (its own chunk).
const gradeBook = store.settings.peek().scorm
  ? import("./lesson/grade-book").then(({ connectGradeBook }) => connectGradeBook(byId("grade-book"), store, actions))
  : null;
hooks?.add({ embed });
// Not in a SCORM package: an LMS serves each upload under a new path, and every one would
// install its own 18 MB offline copy on each student's device.
if (!store.settings.peek().scorm) registerOffline(byId("update"));
keepScrollersFocusable(store);

// Then the view: the scene is draggable while Python is still loading. Whatever becomes of the
// 3D view (no WebGL, a renderer that throws, a chunk that fails to load), the panels, the lesson
// and the toolbar below still mount, around the flat drawing.
async function mountAnyView(stage: HTMLElement): Promise<ViewHandle> {
  let reason = "this browser has WebGL turned off";
  let detail: string | undefined;
  if (viewChunk) {
    try {
      const { mountView } = await viewChunk;
      return mountView(stage, store, actions, { look: theme.look });
    } catch (err) {
      console.warn("The 3D view could not start; drawing it flat instead.", err);
      stage.replaceChildren(); // whatever the failed view had put there
      reason = "WebGL could not start in this browser";
      detail = err instanceof Error ? err.message : String(err);
    }
  }
  const { mountFlatView } = await import("./view/flat");
  return mountFlatView(stage, store, actions, { reason, detail });
}
const view = await mountAnyView(byId("stage"));
hooks?.add({ view });
void gradeBook?.then((book) => hooks?.add({ gradeBook: book }));
// The scene is drawn and can be dragged before the panels are built: each part below is its
// own task, so a pointer press waits for one part at most, never for all of them.
await afterNextPaint();

const { mountPanels } = await panelsChunk;
mountPanels(
  {
    engine: byId("engine"),
    verdict: byId("verdict-panel"),
    equation: byId("equation-panel"),
    solution: byId("solution-panel"),
  },
  store,
  { onRetry: () => solver?.restart() },
);
await yieldToInput();
const { mountLesson } = await lessonChunk;
const lesson = mountLesson(
  {
    tabs: byId("lesson-tabs"),
    walkthrough: byId("walkthrough-panel"),
    gallery: byId("gallery-panel"),
    python: byId("python-panel"),
    exercise: byId("exercise-panel"),
    uvInset: byId("uv-panel"),
    distance: byId("distance-panel"),
    modeSwitch: byId("mode-switch"),
    stage: byId("stage"),
  },
  store,
  actions,
  view,
  solver,
);
hooks?.add({ python: lesson.python });
mountWelcome(byId("welcome"), store, actions);
await yieldToInput();
const { mountSolidPanel } = await solidChunk;
mountSolidPanel(byId("solid-panel"), store, actions, solid, byId("stage"));
await yieldToInput();
const { mountToolbar } = await toolbarChunk;
mountToolbar(byId("toolbar"), store, actions, view);
