// Wiring only: one store, and the modules that read or write it.
import "./style.css";
import { createStore } from "./state/store";
import { parseHash } from "./state/hash";
import { applyPaletteToCss } from "./state/palette";
import { connectSolver } from "./solver";
import { mountView } from "./view";
import { mountCoordinates } from "./inputs/coordinates";
import { syncHash } from "./inputs/hash-sync";
import { mountNotices } from "./panels/notices";
import { mountPanels } from "./panels";
import { threeRaysPerSecond } from "./solver/js-baseline";

applyPaletteToCss();
const initial = parseHash(location.hash);
const store = createStore(initial.scene, initial.settings);
store.notices.value = initial.problems;
const byId = (id: string) => document.getElementById(id)!;

// The view first: the scene is draggable while Python is still loading.
const view = mountView(byId("stage"), store);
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
syncHash(store);

// Test and debugging hook: the store (read-only use), the view's projection, the solver client.
Object.assign(window, { __raytri: { store, view, solver, bench: { threeRaysPerSecond } } });
