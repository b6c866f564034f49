// Locked handles (lock=v1,v2,v3 in the hash): an embedding page's choice of what students may not
// move. The one rule every user input path (drag, keys, typed coordinates) asks; the embedding
// page itself (raytri:set, the hash) may still move them.
import type { HandleName } from "./scene";
import type { Settings } from "./settings";

export const isLocked = (settings: Pick<Settings, "lock">, name: HandleName): boolean => settings.lock.includes(name);
