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

export const isFiniteVec3 = (value: unknown): value is Vec3 =>
  Array.isArray(value) && value.length === 3 && value.every((x) => typeof x === "number" && Number.isFinite(x));

export const sameVec3 = (a: Vec3, b: Vec3): boolean => a[0] === b[0] && a[1] === b[1] && a[2] === b[2];

export const sameScene = (a: Scene, b: Scene): boolean => HANDLE_NAMES.every((name) => sameVec3(a[name], b[name]));

/** Where a handle is drawn: the ray's tip sits at P + r, every other handle at its own point. */
export function handlePosition(scene: Scene, name: HandleName): Vec3 {
  if (name !== "r") return scene[name];
  const [P, r] = [scene.P, scene.r];
  return [P[0] + r[0], P[1] + r[1], P[2] + r[2]];
}

/**
 * The scene after moving one handle to `position`. Moving P carries the ray along (r is kept);
 * moving the tip changes r. A move that would make r the zero vector is refused (the scene is
 * returned unchanged), since a ray needs a direction.
 */
export function moveHandle(scene: Scene, name: HandleName, position: Vec3): Scene {
  if (!isFiniteVec3(position)) return scene;
  if (name !== "r") return { ...scene, [name]: position };
  const r: Vec3 = [position[0] - scene.P[0], position[1] - scene.P[1], position[2] - scene.P[2]];
  return r.every((x) => x === 0) ? scene : { ...scene, r };
}
