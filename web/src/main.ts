// Wiring only: one store, and the modules that read or write it.
import "./style.css";
import { createStore } from "./state/store";
import { parseHash } from "./state/hash";
import { connectSolver } from "./solver";
import { mountView } from "./view";
import { mountCoordinates } from "./inputs/coordinates";
import { syncHash } from "./inputs/hash-sync";
import { mountNotices } from "./panels/notices";
import { mountPanels } from "./panels";
import { mountLesson } from "./lesson";
import { mergeQueryIntoHash } from "./embed/params";
import { connectBridge } from "./embed/bridge";
import { mountPanelChoice } from "./embed/panels";
import { mountTheme } from "./theme";
import { registerPresenterKeys } from "./present/presenter";
import { mountToolbar } from "./share/toolbar";
import { registerOffline } from "./offline/register";
import { keepScrollersFocusable } from "./a11y/scrollers";

// ?embed=1 (and any other setting) in the query counts as if it were in the hash.
const merged = mergeQueryIntoHash(location.search, location.hash);
if (merged !== location.hash) history.replaceState(history.state, "", merged);
const initial = parseHash(location.hash);
const store = createStore(initial.scene, initial.settings);
store.notices.value = initial.problems;
const byId = (id: string) => document.getElementById(id)!;
const theme = mountTheme(store);
mountPanelChoice(store);

// The view first: the scene is draggable while Python is still loading.
const view = mountView(byId("stage"), store, { look: theme.look });
const solver = connectSolver(store);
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
mountCoordinates(byId("handles-panel"), store);
mountNotices(byId("notices"), store);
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
syncHash(store);
mountToolbar(byId("toolbar"), store, view);
registerPresenterKeys(store);
const embed = connectBridge(store);
registerOffline(byId("update"));
keepScrollersFocusable(store);

// Test and debugging hook: the store (read-only use), the view's projection, the solver client,
// the Python tab's files, the embedding bridge's message counts.
Object.assign(window, { __raytri: { store, view, solver, python: lesson.python, embed } });
