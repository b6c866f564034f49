// The triangle's plane, drawn in its own coordinates: a faint patch v1 + u e12 + v e13 over a
// (u, v) window centred on the triangle, lines of constant u (parallel to e13) and constant v
// (parallel to e12), and the three outside half-planes u < 0, v < 0, u + v > 1 tinted like the
// (u, v) inset (overlapping corners are outside twice, so darker). Also the faint drop lines from
// P, the vertices and the crossing point down to the floor z = 0, so heights read at a glance.
// Geometry is rebuilt only when the scene (or the crossing) changes, never per frame.
import {
  BufferAttribute,
  BufferGeometry,
  DoubleSide,
  Float32BufferAttribute,
  Group,
  LineBasicMaterial,
  LineDashedMaterial,
  LineSegments,
  Mesh,
  MeshBasicMaterial,
  Points,
  PointsMaterial,
} from "three";
import type { Scene, Vec3 } from "../state/scene";
import { cross, dot, normalDisplayLength, sub } from "./math";
import { themed } from "./theme";

type UV = [number, number];

/** Half the side of the (u, v) window around the centroid (1/3, 1/3): the inset's window. */
const BASE_HALF = 1.25;
/** The window grows to take in P's foot on the plane, up to this half side. */
const MAX_HALF = 4;
const PATCH_OPACITY = 0.05;
const TINT_OPACITY = 0.07;
const GRID_OPACITY = 0.28;
const DROP_OPACITY = 0.4;

export const DROP_NAMES = ["P", "v1", "v2", "v3", "p"] as const;
export type DropName = (typeof DROP_NAMES)[number];

export interface PlaneGeometry {
  /** The patch's corners in world space, in order (u0,v0) (u1,v0) (u1,v1) (u0,v1); null: no plane. */
  corners: Vec3[] | null;
  /** The patch's unit normal, from its own corners; null: no plane. */
  normal: Vec3 | null;
  /** The (u, v) window of the patch. */
  window: { u: [number, number]; v: [number, number] } | null;
  /** Whether the outside half-planes are tinted now. */
  tinted: boolean;
  /** Drop lines shown now: from a point straight down to the floor z = 0. */
  drops: { name: DropName; from: Vec3; to: Vec3 }[];
}

/** The convex polygon `poly` cut to a·(u, v) ≥ b (Sutherland–Hodgman, one edge). */
export function clipHalfPlane(poly: readonly UV[], a: UV, b: number): UV[] {
  const out: UV[] = [];
  const side = (p: UV) => a[0] * p[0] + a[1] * p[1] - b;
  for (let i = 0; i < poly.length; i++) {
    const p = poly[i]!;
    const q = poly[(i + 1) % poly.length]!;
    const sp = side(p);
    const sq = side(q);
    if (sp >= 0) out.push(p);
    if (sp >= 0 !== sq >= 0) {
      const t = sp / (sp - sq);
      out.push([p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])]);
    }
  }
  return out;
}

/**
 * The (u, v) window of the patch: centred on the centroid, large enough for the inset's window
 * and for P's foot on the plane (orthogonal projection; for sizing only, never an answer).
 */
export function planeWindow(scene: Scene): { u: [number, number]; v: [number, number] } | null {
  const e12 = sub(scene.v2, scene.v1);
  const e13 = sub(scene.v3, scene.v1);
  if (normalDisplayLength(cross(e12, e13), e12, e13) === 0) return null;
  const w = sub(scene.P, scene.v1);
  const [a, b, c] = [dot(e12, e12), dot(e12, e13), dot(e13, e13)];
  const det = a * c - b * b;
  const fu = (c * dot(w, e12) - b * dot(w, e13)) / det;
  const fv = (a * dot(w, e13) - b * dot(w, e12)) / det;
  const reach = Math.max(Math.abs(fu - 1 / 3), Math.abs(fv - 1 / 3)) + 0.35;
  const half = Math.min(MAX_HALF, Math.max(BASE_HALF, Number.isFinite(reach) ? reach : 0));
  return { u: [1 / 3 - half, 1 / 3 + half], v: [1 / 3 - half, 1 / 3 + half] };
}

/** Grid values in [lo, hi] at a step of 0.5 (1 in a large window), the lines through 0 included. */
function gridValues(lo: number, hi: number): number[] {
  const step = hi - lo > 5 ? 1 : 0.5;
  const values: number[] = [];
  for (let k = Math.ceil(lo / step); k * step <= hi; k++) values.push(k * step);
  return values;
}

export class PlaneView {
  readonly group = new Group();
  private readonly patch: Mesh<BufferGeometry, MeshBasicMaterial>;
  private readonly tints: Mesh<BufferGeometry, MeshBasicMaterial>;
  private readonly gridLines: LineSegments<BufferGeometry, LineBasicMaterial>;
  private readonly drops: LineSegments<BufferGeometry, LineDashedMaterial>;
  private readonly feet: Points<BufferGeometry, PointsMaterial>;
  private state: PlaneGeometry = { corners: null, normal: null, window: null, tinted: false, drops: [] };
  private scene: Scene | null = null;
  private crossing: Vec3 | null = null;
  private tinted = true;

  constructor() {
    this.group.name = "plane";
    const face = (opacity: number, token: "triangle" | "page.bad") =>
      themed(new MeshBasicMaterial({ transparent: true, opacity, side: DoubleSide, depthWrite: false }), {
        color: token,
      });
    this.patch = new Mesh(new BufferGeometry(), face(PATCH_OPACITY, "triangle"));
    this.patch.name = "plane-patch";
    this.tints = new Mesh(new BufferGeometry(), face(TINT_OPACITY, "page.bad"));
    this.tints.name = "plane-outside";
    this.gridLines = new LineSegments(
      new BufferGeometry(),
      themed(new LineBasicMaterial({ transparent: true, opacity: GRID_OPACITY, depthWrite: false }), {
        color: "triangle",
      }),
    );
    this.gridLines.name = "plane-grid";
    // Drawn before the triangle's face and edges (renderOrder 0), after the floor (−1).
    this.patch.renderOrder = this.tints.renderOrder = this.gridLines.renderOrder = -0.5;
    this.drops = new LineSegments(
      new BufferGeometry(),
      themed(
        new LineDashedMaterial({
          dashSize: 0.06,
          gapSize: 0.06,
          transparent: true,
          opacity: DROP_OPACITY,
          depthWrite: false,
        }),
        { color: "guide.drop" },
      ),
    );
    this.drops.name = "drop-lines";
    this.feet = new Points(
      new BufferGeometry(),
      themed(
        new PointsMaterial({
          size: 4,
          sizeAttenuation: false,
          transparent: true,
          opacity: DROP_OPACITY,
          depthWrite: false,
        }),
        { color: "guide.drop" },
      ),
    );
    this.feet.name = "drop-feet";
    for (const o of [this.patch, this.tints, this.gridLines, this.drops, this.feet]) o.frustumCulled = false;
    this.group.add(this.patch, this.tints, this.gridLines, this.drops, this.feet);
  }

  /** The scene changed: rebuild the patch, its grid and tints, and the drop lines. */
  update(scene: Scene): void {
    this.scene = scene;
    const window = planeWindow(scene);
    if (!window) {
      this.patch.visible = this.tints.visible = this.gridLines.visible = false;
      this.state = { corners: null, normal: null, window: null, tinted: false, drops: [] };
    } else {
      const { v1: a, v2: b, v3: c } = scene;
      const at = ([u, v]: UV): Vec3 => [
        a[0] + u * (b[0] - a[0]) + v * (c[0] - a[0]),
        a[1] + u * (b[1] - a[1]) + v * (c[1] - a[1]),
        a[2] + u * (b[2] - a[2]) + v * (c[2] - a[2]),
      ];
      const [u0, u1] = window.u;
      const [v0, v1] = window.v;
      const square: UV[] = [
        [u0, v0],
        [u1, v0],
        [u1, v1],
        [u0, v1],
      ];
      setPolygons(this.patch.geometry, [square.map(at)]);
      const outside = [
        clipHalfPlane(square, [-1, 0], 0), // u < 0
        clipHalfPlane(square, [0, -1], 0), // v < 0
        clipHalfPlane(square, [1, 1], 1), // u + v > 1
      ].filter((p) => p.length >= 3);
      setPolygons(
        this.tints.geometry,
        outside.map((p) => p.map(at)),
      );
      const lines: number[] = [];
      for (const u of gridValues(u0, u1)) lines.push(...at([u, v0]), ...at([u, v1]));
      for (const v of gridValues(v0, v1)) lines.push(...at([u0, v]), ...at([u1, v]));
      this.gridLines.geometry.setAttribute("position", new Float32BufferAttribute(lines, 3));
      this.gridLines.geometry.computeBoundingSphere();
      const corners = square.map(at);
      const normal = cross(sub(corners[1]!, corners[0]!), sub(corners[3]!, corners[0]!));
      const len = Math.hypot(...normal);
      this.state = {
        corners,
        normal: [normal[0] / len, normal[1] / len, normal[2] / len],
        window,
        tinted: false,
        drops: [],
      };
      this.patch.visible = this.gridLines.visible = true;
    }
    this.updateDrops();
  }

  /** The crossing point to drop a line from (Python's, shown), or null. */
  setCrossing(point: Vec3 | null): void {
    if (point === this.crossing || (point && this.crossing && point.every((x, i) => x === this.crossing![i]))) return;
    this.crossing = point;
    this.updateDrops();
  }

  /** Tint the outside half-planes (ray mode with the answer shown), or not. */
  setTinted(on: boolean): void {
    this.tinted = on;
    this.tints.visible = on && this.state.corners !== null;
  }

  geometry(): PlaneGeometry {
    return {
      ...this.state,
      tinted: this.tints.visible && this.group.visible,
      drops: this.group.visible ? this.state.drops : [],
    };
  }

  private updateDrops(): void {
    const scene = this.scene;
    if (!scene) return;
    this.tints.visible = this.tinted && this.state.corners !== null;
    const from: [DropName, Vec3][] = [
      ["P", scene.P],
      ["v1", scene.v1],
      ["v2", scene.v2],
      ["v3", scene.v3],
    ];
    if (this.crossing) from.push(["p", this.crossing]);
    const drops = from
      .filter(([, p]) => Math.abs(p[2]) > 1e-9 && p.every(Number.isFinite))
      .map(([name, p]) => ({ name, from: p, to: [p[0], p[1], 0] as Vec3 }));
    this.state.drops = drops;
    const positions = drops.flatMap((d) => [...d.from, ...d.to]);
    this.drops.geometry.setAttribute("position", new Float32BufferAttribute(positions, 3));
    this.drops.computeLineDistances();
    this.feet.geometry.setAttribute(
      "position",
      new Float32BufferAttribute(
        drops.flatMap((d) => d.to),
        3,
      ),
    );
    this.drops.visible = this.feet.visible = drops.length > 0;
  }
}

/** Convex polygons (3D points in order) as triangle fans in one geometry. */
function setPolygons(geometry: BufferGeometry, polygons: Vec3[][]): void {
  const positions: number[] = [];
  const index: number[] = [];
  for (const points of polygons) {
    const base = positions.length / 3;
    for (const p of points) positions.push(...p);
    for (let i = 1; i + 1 < points.length; i++) index.push(base, base + i, base + i + 1);
  }
  geometry.setAttribute("position", new BufferAttribute(new Float32Array(positions), 3));
  geometry.setIndex(index);
  geometry.computeBoundingSphere();
}
