// Text labels drawn by CSS2DRenderer: plain DOM, text set through textContent only.
import { Vector2, Vector3 } from "three";
import { CSS2DObject } from "three/addons/renderers/CSS2DRenderer.js";
import { cssVar, type ColorToken } from "../state/palette";
import type { Stage } from "./stage";

export interface LabelOptions {
  /** The palette token of the text's colour (a CSS variable, so it follows the theme). */
  color: ColorToken;
  /** Subscript after the main text, e.g. "12" for e₁₂. */
  sub?: string;
  /** Italic like a maths symbol (default true). */
  symbol?: boolean;
  /** Extra class, e.g. "rt-label--axis". */
  className?: string;
}

/**
 * A label "text" with an optional subscript. Its textContent is text + sub ("v1", "e12"),
 * so tests and screen readers read the lecture's names.
 */
export function makeLabel(text: string, options: LabelOptions): CSS2DObject {
  const element = document.createElement("div");
  element.className = `rt-label${options.symbol === false ? "" : " rt-label--symbol"}`;
  if (options.className) element.classList.add(options.className);
  element.style.color = cssVar(options.color);
  element.dataset.label = text + (options.sub ?? "");
  const main = document.createElement("span");
  main.textContent = text;
  element.append(main);
  if (options.sub) {
    const sub = document.createElement("sub");
    sub.textContent = options.sub;
    element.append(sub);
  }
  const label = new CSS2DObject(element);
  label.center.set(0.5, 0.5);
  return label;
}

const _a = new Vector2();
const _b = new Vector2();

/**
 * Put `label` `gapPx` CSS pixels from `anchor` on screen, on the side away from `awayFrom`
 * (as the camera sees them); straight up when the two coincide on screen.
 */
export function placeAway(label: CSS2DObject, anchor: Vector3, awayFrom: Vector3, gapPx: number, stage: Stage): void {
  stage.toScreen(anchor, _a);
  stage.toScreen(awayFrom, _b);
  let dx = _a.x - _b.x;
  let dy = _a.y - _b.y;
  const len = Math.hypot(dx, dy);
  if (len < 1 || !Number.isFinite(len)) [dx, dy] = [0, -1];
  else [dx, dy] = [dx / len, dy / len];
  stage.offsetOnScreen(anchor, dx * gapPx, dy * gapPx, label.position);
}

/**
 * Put `label` beside the segment a → b near its point at fraction `t`, `gapPx` to one side on
 * screen (`side` +1 or −1: right or left of the direction a → b).
 */
export function placeBeside(
  label: CSS2DObject,
  a: Vector3,
  b: Vector3,
  t: number,
  gapPx: number,
  side: 1 | -1,
  stage: Stage,
): void {
  stage.toScreen(a, _a);
  stage.toScreen(b, _b);
  let dx = _b.x - _a.x;
  let dy = _b.y - _a.y;
  const len = Math.hypot(dx, dy);
  if (len < 1 || !Number.isFinite(len)) [dx, dy] = [0, 1];
  else [dx, dy] = [dx / len, dy / len];
  _at.copy(a).lerp(b, t);
  // The screen normal of the direction (dx, dy) in y-down coordinates, turned to `side`.
  stage.offsetOnScreen(_at, -dy * gapPx * side, dx * gapPx * side, label.position);
}
const _at = new Vector3();
