// Keyboard moves of a focused handle: pure, so the key map is unit-tested. Steps follow the
// scene's size (state/precision.ts): 0.1 in the default scene, 1e-7 in a 2e-6 scene.
import { addStep, keyStep } from "../state/precision";
import type { Scene, Vec3 } from "../state/scene";

/** The keys of a focused handle (keyMove below), for the Coordinates table's line and the "?" help. */
export const HANDLE_KEYS: readonly { keys: string; does: string }[] = [
  { keys: "← → ↑ ↓", does: "move x and y" },
  { keys: "Alt+↑ / Alt+↓", does: "moves z (depth)" },
  { keys: "Shift+arrow", does: "steps 10× larger" },
];

export const KEY_HELP = HANDLE_KEYS.map((k) => `${k.keys} ${k.does}`).join(" · ");

/** The axis and direction a key moves a focused handle along, or null for keys it does not use. */
export function keyMove(event: Pick<KeyboardEvent, "key" | "altKey">): { axis: 0 | 1 | 2; sign: 1 | -1 } | null {
  switch (event.key) {
    case "ArrowLeft":
      return { axis: 0, sign: -1 };
    case "ArrowRight":
      return { axis: 0, sign: 1 };
    case "ArrowUp":
      return { axis: event.altKey ? 2 : 1, sign: 1 };
    case "ArrowDown":
      return { axis: event.altKey ? 2 : 1, sign: -1 };
    default:
      return null;
  }
}

/**
 * The handle's value after one key step, touching only the moved coordinate; or the reason the
 * step cannot be taken (too small for a coordinate that large).
 */
export function nudge(
  scene: Scene,
  value: Vec3,
  event: Pick<KeyboardEvent, "key" | "altKey" | "shiftKey">,
): Vec3 | string | null {
  const move = keyMove(event);
  if (!move) return null;
  const step = keyStep(scene, event.shiftKey) * move.sign;
  const x = value[move.axis]!;
  const moved = addStep(x, step);
  if (moved === null) return `a step of ${Math.abs(step)} cannot change ${"xyz"[move.axis]} = ${x} in double precision`;
  const next = [...value] as [number, number, number];
  next[move.axis] = moved;
  return next;
}
