// Connects the store to the Python solver: every new Scene is sent (coalesced), every answer
// lands in store.result, tagged with the Scene it answers.
import { effect } from "@preact/signals-core";
import type { Store } from "../state/store";
import { SolverClient } from "./client";
import type { WorkerLike } from "./protocol";
import { SOLVER_SOURCES } from "./sources";
import { connectFan } from "./fan";

export function connectSolver(store: Store): SolverClient {
  const client = new SolverClient({
    createWorker: () =>
      new Worker(new URL("./worker.ts", import.meta.url), { type: "module", name: "raytri-python" }) as WorkerLike,
    init: { type: "init", indexURL: new URL("pyodide/", document.baseURI).href, sources: SOLVER_SOURCES },
    onEngine: (state) => (store.engine.value = state),
    onResult: (result) => (store.result.value = result),
    onFan: (fan) => (store.fan.value = fan),
    onFanError: (_job, message) => (store.notices.value = [...store.notices.peek(), `The ray fan failed: ${message}`]),
    heartbeatMs: 1000,
  });
  effect(() => client.solve(store.scene.value));
  connectFan(store, client);
  return client;
}
