// Distance mode's map of the triangle's plane: the seven regions that decide where the closest
// point lies (the face, the strip outside each edge, the wedge outside each vertex), shaded
// faintly, with the one Python's closest_point names drawn stronger. For the picture only: the
// region itself is Python's answer, never computed here.
import { BufferAttribute, BufferGeometry, DoubleSide, Group, Mesh, MeshBasicMaterial, Vector3 } from "three";
import type { ColorToken } from "../state/palette";
import type { Result } from "../state/result";
import type { Vec3 } from "../state/scene";
import { themed } from "./theme";

export const REGION_NAMES = ["face", "e12", "e13", "e23", "v1", "v2", "v3"] as const;
export type RegionName = (typeof REGION_NAMES)[number];

/** How far the strips and wedges reach, in multiples of the triangle's longest edge. */
const REACH = 1.5;
const FAINT = 0.1;
const STRONG = 0.35;
/** The face like the crossing point, the edges like their vectors (e23 like the fan's u + v > 1). */
const TOKENS: Record<RegionName, ColorToken> = {
  face: "point",
  e12: "e12",
  e13: "e13",
  e23: "fanSum",
  v1: "triangle",
  v2: "triangle",
  v3: "triangle",
};

/**
 * The seven regions of the plane of v1 v2 v3 as convex polygons (3D points, in order): a point of
 * the plane whose closest point of the triangle is inside the face, on an edge or at a vertex.
 * Strips and wedges are cut off at `reach` from the triangle. Null for a degenerate triangle.
 */
export function regionPolygons(v1: Vec3, v2: Vec3, v3: Vec3, reach: number): Record<RegionName, Vector3[]> | null {
  const [a, b, c] = [v1, v2, v3].map((v) => new Vector3().fromArray(v)) as [Vector3, Vector3, Vector3];
  const n = new Vector3().subVectors(b, a).cross(new Vector3().subVectors(c, a));
  if (!(n.lengthSq() > 0) || !Number.isFinite(n.lengthSq())) return null;
  // The outward unit normal of edge p→q within the plane (away from the third vertex).
  const out = (p: Vector3, q: Vector3, other: Vector3) => {
    const o = new Vector3().subVectors(q, p).cross(n).normalize();
    return o.dot(new Vector3().subVectors(other, p)) > 0 ? o.negate() : o;
  };
  const o12 = out(a, b, c);
  const o13 = out(a, c, b);
  const o23 = out(b, c, a);
  const at = (p: Vector3, ...dirs: Vector3[]) => dirs.reduce((q, d) => q.addScaledVector(d, reach), p.clone());
  const strip = (p: Vector3, q: Vector3, o: Vector3) => [p.clone(), q.clone(), at(q, o), at(p, o)];
  const wedge = (p: Vector3, o1: Vector3, o2: Vector3) => [p.clone(), at(p, o1), at(p, o1, o2), at(p, o2)];
  return {
    face: [a.clone(), b.clone(), c.clone()],
    e12: strip(a, b, o12),
    e13: strip(a, c, o13),
    e23: strip(b, c, o23),
    v1: wedge(a, o12, o13),
    v2: wedge(b, o12, o23),
    v3: wedge(c, o13, o23),
  };
}

export class RegionsView {
  readonly group = new Group();
  private readonly meshes = new Map<RegionName, Mesh<BufferGeometry, MeshBasicMaterial>>();
  private shownKey = "";
  /** The region drawn stronger (Python's), or null. */
  highlighted: RegionName | null = null;

  constructor() {
    this.group.name = "distance-regions";
    for (const name of REGION_NAMES) {
      const material = themed(
        new MeshBasicMaterial({ transparent: true, opacity: FAINT, side: DoubleSide, depthWrite: false }),
        { color: TOKENS[name] },
      );
      const mesh = new Mesh(new BufferGeometry(), material);
      mesh.name = `region-${name}`;
      mesh.renderOrder = 1;
      this.meshes.set(name, mesh);
      this.group.add(mesh);
    }
    this.group.visible = false;
  }

  /** Shows the regions of Python's answer when `on` (distance mode), its own region stronger. */
  update(result: Result | null, on: boolean): void {
    const c = result?.ok ? result.closest : null;
    const { v1, v2, v3 } = result?.scene ?? { v1: null, v2: null, v3: null };
    this.group.visible = on && c !== null && c.region !== null && v1 !== null;
    if (!this.group.visible || !result || !v1 || !v2 || !v3) {
      this.highlighted = null;
      return;
    }
    const key = JSON.stringify([v1, v2, v3]);
    if (key !== this.shownKey) {
      const longest = Math.max(
        ...[
          [v1, v2],
          [v1, v3],
          [v2, v3],
        ].map(([p, q]) => Math.hypot(...p!.map((x, i) => x - q![i]!))),
      );
      const polygons = regionPolygons(v1, v2, v3, REACH * longest);
      this.group.visible = polygons !== null;
      if (!polygons) return;
      this.shownKey = key;
      for (const name of REGION_NAMES) setPolygon(this.meshes.get(name)!.geometry, polygons[name]);
    }
    this.highlighted = (REGION_NAMES as readonly string[]).includes(c!.region!) ? (c!.region as RegionName) : null;
    for (const [name, mesh] of this.meshes) mesh.material.opacity = name === this.highlighted ? STRONG : FAINT;
  }
}

/** A convex polygon as a triangle fan. */
function setPolygon(geometry: BufferGeometry, points: Vector3[]): void {
  const positions = new Float32Array(points.flatMap((p) => [p.x, p.y, p.z]));
  const index: number[] = [];
  for (let i = 1; i + 1 < points.length; i++) index.push(0, i, i + 1);
  geometry.setAttribute("position", new BufferAttribute(positions, 3));
  geometry.setIndex(index);
  geometry.computeBoundingSphere();
}
