// How finely input moves a coordinate, relative to the scene's own size, so a 2e-6 scene and a
// 1e6 scene move alike: keyboard steps, and the rounding of dragged values (links stay short).
// Coordinates that did not move are never touched. Pure, so it is unit-tested.
import { HANDLE_NAMES, handlePosition, type Scene, type Vec3 } from "./scene";

/** The size of the scene: the largest extent of the box around every handle (never 0). */
export function sceneScale(scene: Scene): number {
  let extent = 0;
  for (let axis = 0; axis < 3; axis++) {
    const values = HANDLE_NAMES.map((name) => handlePosition(scene, name)[axis]!);
    extent = Math.max(extent, Math.max(...values) - Math.min(...values));
  }
  return Number.isFinite(extent) && extent > 0 ? extent : 1;
}

/** The power of ten at or below x (x > 0). */
const decade = (x: number): number => 10 ** Math.floor(Math.log10(x));

/** An arrow key's step: a tenth of the scene's decade (0.1 for the default scene), Shift ×10. */
export const keyStep = (scene: Scene, big: boolean): number => decade(sceneScale(scene)) * (big ? 1 : 0.1);

/** The rounding of dragged values: a thousandth of the scene's decade (0.001 by default). */
export const dragGrain = (scene: Scene): number => decade(sceneScale(scene)) * 1e-3;

/** x rounded to a multiple of `step`, written with no more digits than the step needs. */
export function snapToStep(x: number, step: number): number {
  if (!(step > 0) || !Number.isFinite(step)) return x;
  const k = Math.round(x / step);
  if (k === 0) return 0;
  const y = k * step;
  const digits = Math.floor(Math.log10(Math.abs(y))) - Math.floor(Math.log10(step)) + 1;
  const clean = Number(y.toPrecision(Math.max(1, Math.min(15, digits))));
  return Number.isFinite(clean) ? clean : y;
}

/**
 * x + step without float dust (0.1 + 0.2 reads 0.3), or null when the step is too small to
 * change x in double precision (1e20 + 0.1 is 1e20).
 */
export function addStep(x: number, step: number): number | null {
  const sum = x + step;
  if (!Number.isFinite(sum)) return null;
  const clean = Number(sum.toPrecision(15));
  return clean === x ? (sum === x ? null : sum) : clean;
}

/** `after` with only the coordinates that really moved snapped to `step`; the others as before. */
export function snapMoved(before: Vec3, after: Vec3, step: number): Vec3 {
  return after.map((x, i) => {
    const old = before[i]!;
    return Math.abs(x - old) <= 1e-9 * step ? old : snapToStep(x, step);
  }) as unknown as Vec3;
}
