// The Scene: the one input value everything else reacts to (see README, "How it is built").
// Names follow the lecture: triangle v1 v2 v3, ray origin P, ray direction r.

export type Vec3 = readonly [number, number, number];

/** The five draggable handles. "r" is the ray's tip, drawn at P + r. */
export const HANDLE_NAMES = ["v1", "v2", "v3", "P", "r"] as const;
export type HandleName = (typeof HANDLE_NAMES)[number];

export type Scene = Readonly<Record<HandleName, Vec3>>;

/** A clean hit near the middle of the triangle, seen from above the plane. */
export const DEFAULT_SCENE: Scene = {
  v1: [0, 0, 0],
  v2: [2, 0, 0],
  v3: [0, 2, 0],
  P: [0.5, 0.5, 1.5],
  r: [0.1, 0.1, -1],
};

/**
 * The largest coordinate the lab accepts. Python forms differences and products of coordinates;
 * below this bound a difference never overflows to infinity.
 */
export const MAX_COORDINATE = 1e300;

/**
 * The one rule for a point or direction, wherever it comes from (a link, a typed number, the
 * embedding page, a case): an array of exactly 3 numbers, no holes, each finite and within
 * ±MAX_COORDINATE. Returns the vector, or why it is refused.
 */
export function checkVec3(value: unknown): Vec3 | string {
  if (!Array.isArray(value)) return "is not a list of 3 numbers";
  if (value.length !== 3) return `needs 3 numbers, got ${value.length}`;
  const out: number[] = [];
  // A plain loop, not every(): every() skips the holes of a sparse array such as [0.5, , 1.5].
  for (let i = 0; i < 3; i++) {
    if (!(i in value)) return `has no number at position ${i + 1}`;
    const x: unknown = value[i];
    if (typeof x !== "number" || !Number.isFinite(x)) return `${describeValue(x)} is not a finite number`;
    if (Math.abs(x) > MAX_COORDINATE) return `${describeValue(x)} is larger than ${MAX_COORDINATE}`;
    out.push(x === 0 ? 0 : x); // −0 reads as 0 everywhere (links, Python, the hook)
  }
  return out as unknown as Vec3;
}

/** checkVec3 for r: also not the zero vector, since a ray needs a direction. */
export function checkDirection(value: unknown): Vec3 | string {
  const v = checkVec3(value);
  if (typeof v === "string") return v;
  return v.every((x) => x === 0) ? "= (0, 0, 0) is no direction" : v;
}

/** checkVec3 or checkDirection, as the handle needs. */
export const checkHandle = (name: HandleName, value: unknown): Vec3 | string =>
  name === "r" ? checkDirection(value) : checkVec3(value);

/**
 * A partial scene from outside (the embedding page, a case, typed coordinates): an object whose
 * keys are handle names, each value passing checkHandle. Returns copies of the vectors, or why
 * the patch is refused.
 */
export function checkScenePatch(patch: unknown): Partial<Record<HandleName, Vec3>> | string {
  if (typeof patch !== "object" || patch === null || Array.isArray(patch)) return "the scene is not an object";
  const keys = Object.keys(patch);
  if (keys.length === 0) return "the scene is empty";
  const out: Partial<Record<HandleName, Vec3>> = {};
  for (const key of keys) {
    if (!(HANDLE_NAMES as readonly string[]).includes(key))
      return `${key.slice(0, 20)} is not one of ${HANDLE_NAMES.join(" ")}`;
    const value = checkHandle(key as HandleName, (patch as Record<string, unknown>)[key]);
    if (typeof value === "string") return `${key} ${value}`;
    out[key as HandleName] = value;
  }
  return out;
}

function describeValue(x: unknown): string {
  const text = typeof x === "string" ? `“${x}”` : String(x);
  return text.length > 40 ? `${text.slice(0, 40)}…` : text;
}

/**
 * A number typed or written in a link, in any form Number() reads (2.5e-3, .5, 0x10); blank
 * text is not 0. Returns NaN for text that is not a number, so checkVec3 refuses it.
 */
export const numberFromText = (text: string): number => (text.trim() === "" ? NaN : Number(text));

export const isFiniteVec3 = (value: unknown): value is Vec3 => typeof checkVec3(value) !== "string";

export const sameVec3 = (a: Vec3, b: Vec3): boolean => a[0] === b[0] && a[1] === b[1] && a[2] === b[2];

export const sameScene = (a: Scene, b: Scene): boolean => HANDLE_NAMES.every((name) => sameVec3(a[name], b[name]));

/** Where a handle is drawn: the ray's tip sits at P + r, every other handle at its own point. */
export function handlePosition(scene: Scene, name: HandleName): Vec3 {
  if (name !== "r") return scene[name];
  const [P, r] = [scene.P, scene.r];
  return [P[0] + r[0], P[1] + r[1], P[2] + r[2]];
}

/**
 * The value a handle drawn at `position` stands for: the point itself, or for the tip of the
 * ray the direction r = position − P.
 */
export function valueAtPosition(scene: Scene, name: HandleName, position: Vec3): Vec3 {
  if (name !== "r") return position;
  return [position[0] - scene.P[0], position[1] - scene.P[1], position[2] - scene.P[2]];
}
