// The postMessage API's messages (README, "Embedding it"): objects whose `type` begins with
// "raytri:". Inbound ones are validated here with the hash's rules; pure, so it is unit-tested.
import type { ClosestPoint, Intersection, Result } from "../state/result";
import { HANDLE_NAMES, isFiniteVec3, type HandleName, type Scene, type Vec3 } from "../state/scene";

export const PREFIX = "raytri:";

/** Messages the app accepts from its parent page. */
export type Inbound = { type: "raytri:set"; scene: Partial<Record<HandleName, Vec3>> } | { type: "raytri:get" };

/** Messages the app sends to its parent page. */
export type Outbound =
  | { type: "raytri:ready"; versions: Record<string, string> }
  | {
      type: "raytri:result";
      scene: Scene;
      /** Python's intersect(...).to_dict(); null when Python could not solve the scene. */
      result: Intersection | null;
      /** Python's closest_point(...).to_dict() for P; null likewise. */
      closest: ClosestPoint | null;
      /** Why there is no answer, when result is null. */
      error?: string;
    };

/** ours: not a raytri: message at all (another script's), left alone. bad: ours but malformed. */
export type Parsed = { message: Inbound } | { ignored: "not ours" } | { ignored: "bad"; reason: string };

export function parseInbound(data: unknown): Parsed {
  if (typeof data !== "object" || data === null || Array.isArray(data)) return { ignored: "not ours" };
  const type = (data as { type?: unknown }).type;
  if (typeof type !== "string" || !type.startsWith(PREFIX)) return { ignored: "not ours" };
  const bad = (reason: string): Parsed => ({ ignored: "bad", reason });
  if (type === "raytri:get") return { message: { type } };
  if (type !== "raytri:set") return bad(`unknown type ${type.slice(0, 40)}`);
  const scene = (data as { scene?: unknown }).scene;
  if (typeof scene !== "object" || scene === null || Array.isArray(scene)) return bad("scene is not an object");
  const keys = Object.keys(scene);
  if (keys.length === 0) return bad("scene is empty");
  const partial: Partial<Record<HandleName, Vec3>> = {};
  for (const key of keys) {
    if (!(HANDLE_NAMES as readonly string[]).includes(key))
      return bad(`${key.slice(0, 20)} is not one of v1 v2 v3 P r`);
    const value: unknown = (scene as Record<string, unknown>)[key];
    if (!isFiniteVec3(value)) return bad(`${key} is not 3 finite numbers`);
    partial[key as HandleName] = [value[0], value[1], value[2]];
  }
  if (partial.r && partial.r.every((x) => x === 0)) return bad("r = (0, 0, 0) is no direction");
  return { message: { type, scene: partial } };
}

/** The raytri:result message for one of Python's answers. */
export function resultMessage(result: Result): Outbound {
  return result.ok
    ? { type: "raytri:result", scene: result.scene, result: result.intersect, closest: result.closest }
    : { type: "raytri:result", scene: result.scene, result: null, closest: null, error: result.error };
}
