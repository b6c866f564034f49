// Connects the store to the Python solver: every new Scene is sent (coalesced), every answer
// is handed to the actions, tagged with the Scene it answers.
import { effect } from "@preact/signals-core";
import type { Actions } from "../state/actions";
import type { Store } from "../state/store";
import { SolverClient } from "./client";
import type { WorkerLike } from "./protocol";
import { SOLVER_SOURCES } from "./sources";
import { connectFan } from "./fan";

export interface SolverHooks {
  /** Every worker made (test hooks only). */
  onWorker?: (worker: WorkerLike) => void;
  /** Asks the worker for its memory figures (benchmark only). */
  memoryHook?: boolean;
}

export function connectSolver(store: Store, actions: Actions, hooks: SolverHooks = {}): SolverClient {
  const client = new SolverClient({
    createWorker: () =>
      new Worker(new URL("./worker.ts", import.meta.url), { type: "module", name: "raytri-python" }) as WorkerLike,
    init: {
      type: "init",
      indexURL: new URL("pyodide/", document.baseURI).href,
      sources: SOLVER_SOURCES,
      memoryHook: hooks.memoryHook === true,
    },
    onEngine: (state) => actions.setEngine(state),
    onResult: (result) => actions.receiveResult(result),
    onFan: (fan) => actions.receiveFan(fan),
    onFanError: (_job, message) => actions.notify(`The ray fan failed: ${message}`),
    heartbeatMs: 1000,
    onWorker: hooks.onWorker,
    privateChannel: true,
  });
  effect(() => client.solve(store.scene.value));
  connectFan(store, actions, client);
  return client;
}
