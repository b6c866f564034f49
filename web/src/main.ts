// Wiring only: one store, and the modules that read or write it.
import "./style.css";
import { createStore } from "./state/store";
import { parseHash } from "./state/hash";
import { connectSolver } from "./solver";
import { mountCoordinates } from "./inputs/coordinates";
import { syncHash } from "./inputs/hash-sync";
import { mountNotices } from "./panels/notices";
import { mergeQueryIntoHash } from "./embed/params";
import { connectBridge } from "./embed/bridge";
import { mountPanelChoice } from "./embed/panels";
import { mountTheme } from "./theme";
import { registerPresenterKeys } from "./present/presenter";
import { registerOffline } from "./offline/register";
import { keepScrollersFocusable } from "./a11y/scrollers";
import { trackLate } from "./state/late";

// For public/startup-check.js: the module runs (it warns when a sandbox refuses it).
document.documentElement.setAttribute("data-app-started", "");

// ?embed=1 (and any other setting) in the query counts as if it were in the hash.
const merged = mergeQueryIntoHash(location.search, location.hash);
if (merged !== location.hash) history.replaceState(history.state, "", merged);
const initial = parseHash(location.hash);
const store = createStore(initial.scene, initial.settings);
store.notices.value = initial.problems;
trackLate(store);
const byId = (id: string) => document.getElementById(id)!;
const theme = mountTheme(store);
mountPanelChoice(store);

// Python first: the worker starts before three.js and KaTeX (separate chunks) are even
// downloaded, so the runtime loads while the rest of the page is parsed.
const solver = connectSolver(store);
const viewChunk = import("./view");
const panelsChunk = import("./panels");
const lessonChunk = import("./lesson");
const toolbarChunk = import("./share/toolbar");
mountCoordinates(byId("handles-panel"), store);
mountNotices(byId("notices"), store);
syncHash(store);
registerPresenterKeys(store);
const embed = connectBridge(store);
registerOffline(byId("update"));
keepScrollersFocusable(store);

// Then the view: the scene is draggable while Python is still loading.
const { mountView } = await viewChunk;
const view = mountView(byId("stage"), store, { look: theme.look });
// Test and debugging hook: the store (read-only use), the view's projection, the solver client,
// the embedding bridge's message counts; KaTeX's work counts, the Python tab's files and a
// benchmark baseline follow.
const hook: Record<string, unknown> = { store, view, solver, embed };
Object.assign(window, { __raytri: hook });

const { mountPanels, texStats } = await panelsChunk;
hook.tex = texStats;
mountPanels(
  store,
  {
    engine: byId("engine"),
    verdict: byId("verdict-panel"),
    equation: byId("equation-panel"),
    solution: byId("solution-panel"),
  },
  { onRetry: () => solver.restart() },
);
const { mountLesson } = await lessonChunk;
const lesson = mountLesson(store, view, solver, {
  tabs: byId("lesson-tabs"),
  walkthrough: byId("walkthrough-panel"),
  gallery: byId("gallery-panel"),
  python: byId("python-panel"),
  exercise: byId("exercise-panel"),
  uvInset: byId("uv-panel"),
  distance: byId("distance-panel"),
  modeSwitch: byId("mode-switch"),
  stage: byId("stage"),
});
hook.python = lesson.python;
const { mountToolbar } = await toolbarChunk;
mountToolbar(byId("toolbar"), store, view);
void import("./solver/js-baseline").then(({ threeRaysPerSecond }) => (hook.bench = { threeRaysPerSecond }));
