// `?embed=1&lock=v1` in the query string is accepted as if it were in the hash (some course
// pages cannot put a hash in an iframe's src). Merged once at start; the hash wins a conflict.
import { hashParams } from "../state/hash";
import { HANDLE_NAMES } from "../state/scene";
import { SETTING_KEYS } from "../state/settings";

const KNOWN = new Set<string>([...HANDLE_NAMES, ...SETTING_KEYS]);

/** The hash with the query's scene and settings keys added where the hash lacks them. */
export function mergeQueryIntoHash(search: string, hash: string): string {
  const fromHash = hashParams(hash);
  const added: string[] = [];
  for (const [key, value] of new URLSearchParams(search)) {
    if (KNOWN.has(key) && !fromHash.has(key)) added.push(`${key}=${encodeURIComponent(value).replace(/%2C/g, ",")}`);
  }
  if (added.length === 0) return hash;
  const rest = hash.replace(/^#/, "");
  return `#${[rest, ...added].filter(Boolean).join("&")}`;
}
