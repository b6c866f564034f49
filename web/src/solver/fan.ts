// In fan mode every new scene (or ray count) asks the worker for the whole fan; outside it,
// nothing is sent and store.fan is cleared.
import { effect } from "@preact/signals-core";
import type { Store } from "../state/store";
import type { SolverClient } from "./client";

export function connectFan(store: Store, client: SolverClient): () => void {
  return effect(() => {
    const { mode, rays } = store.settings.value;
    const scene = store.scene.value;
    if (mode === "fan") client.fan({ scene, count: rays });
    else {
      client.fan(null);
      store.fan.value = null;
    }
  });
}
