// Keyboard moves of a focused handle: pure, so the key map is unit-tested.
import type { Vec3 } from "../state/scene";

export const KEY_HELP = "Arrow keys move x and y · Alt+↑/↓ moves z (depth) · Shift: steps of 1 instead of 0.1";

/** The offset a key press applies to a focused handle, or null for keys it does not use. */
export function keyOffset(event: Pick<KeyboardEvent, "key" | "shiftKey" | "altKey">): Vec3 | null {
  const step = event.shiftKey ? 1 : 0.1;
  switch (event.key) {
    case "ArrowLeft":
      return [-step, 0, 0];
    case "ArrowRight":
      return [step, 0, 0];
    case "ArrowUp":
      return event.altKey ? [0, 0, step] : [0, step, 0];
    case "ArrowDown":
      return event.altKey ? [0, 0, -step] : [0, -step, 0];
    default:
      return null;
  }
}

/** Adds an offset, rounding away float dust so 0.1 + 0.2 shows as 0.3 after two key presses. */
export function nudge(position: Vec3, offset: Vec3): Vec3 {
  const round = (x: number) => Math.round(x * 1e9) / 1e9;
  return [round(position[0] + offset[0]), round(position[1] + offset[1]), round(position[2] + offset[2])];
}
