// Wiring only: one store, and the modules that read or write it.
import "./style.css";
import { createStore } from "./state/store";
import { parseHash } from "./state/hash";
import { applyPaletteToCss } from "./state/palette";
import { connectSolver } from "./solver";

applyPaletteToCss();
const initial = parseHash(location.hash);
const store = createStore(initial.scene);
store.notices.value = initial.problems;
const solver = connectSolver(store);

// Test and debugging hook: the store (read-only use) and the solver client.
Object.assign(window, { __raytri: { store, solver } });
