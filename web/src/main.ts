// Wiring only: one store, and the modules that read or write it.
import "./style.css";
import { createStore } from "./state/store";
import { parseHash } from "./state/hash";
import { applyPaletteToCss } from "./state/palette";
import { connectSolver } from "./solver";
import { mountCoordinates } from "./inputs/coordinates";
import { syncHash } from "./inputs/hash-sync";
import { mountNotices } from "./panels/notices";

applyPaletteToCss();
const initial = parseHash(location.hash);
const store = createStore(initial.scene, initial.settings);
store.notices.value = initial.problems;
const byId = (id: string) => document.getElementById(id)!;

// Python first: the worker starts before three.js and KaTeX (separate chunks) are even
// downloaded, so the runtime loads while the rest of the page is parsed.
const solver = connectSolver(store);
const viewChunk = import("./view");
const panelsChunk = import("./panels");
// Then the view: the scene is draggable while Python is still loading.
const { mountView } = await viewChunk;
const view = mountView(byId("stage"), store);
const { mountPanels } = await panelsChunk;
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
const { threeRaysPerSecond } = await import("./solver/js-baseline");
Object.assign(window, { __raytri: { store, view, solver, bench: { threeRaysPerSecond } } });
