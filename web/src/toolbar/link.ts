// The permalink of what is on screen: this page's address with the scene and the settings in the
// hash (the same text hash-sync writes, but current now, not after its debounce).
import { toHash } from "../state/hash";
import type { Store } from "../state/store";

export function permalink(store: Store, location: Pick<Location, "href" | "hash"> = window.location): string {
  const url = new URL(location.href);
  url.search = ""; // ?embed=1 was merged into the hash at start
  url.hash = toHash(store.scene.peek(), store.settings.peek()).replace(/^#/, "");
  return url.href;
}
