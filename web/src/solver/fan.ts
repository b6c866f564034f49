// In fan mode every new scene (or ray count, or cone) asks the worker for the whole fan; outside it,
// nothing is sent and the fan is cleared.
import { effect } from "@preact/signals-core";
import type { Actions } from "../state/actions";
import type { Store } from "../state/store";
import type { SolverClient } from "./client";

export function connectFan(store: Store, actions: Actions, client: SolverClient): () => void {
  return effect(() => {
    const { mode, rays, cone } = store.settings.value;
    const scene = store.scene.value;
    if (mode === "fan") client.fan({ scene, count: rays, cone });
    else {
      client.fan(null);
      actions.receiveFan(null);
    }
  });
}
