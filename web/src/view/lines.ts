// Thick lines (Line2, width in CSS pixels) and arrows built on them. Positions are updated in
// place (no new buffers per move), and arrow heads keep a constant size on screen.
import { ConeGeometry, Group, Mesh, MeshBasicMaterial, Quaternion, Vector3 } from "three";
import { Line2 } from "three/addons/lines/Line2.js";
import { LineGeometry } from "three/addons/lines/LineGeometry.js";
import { LineMaterial } from "three/addons/lines/LineMaterial.js";
import type { InterleavedBufferAttribute } from "three";
import type { ColorToken } from "../state/palette";
import type { Stage } from "./stage";
import { themed } from "./theme";

export interface LineStyle {
  /** The palette token of the line's colour (it follows the theme). */
  color: ColorToken;
  /** Width in CSS pixels. */
  width: number;
  /** Dash and gap lengths in world units, for a dashed line. */
  dash?: { size: number; gap: number };
  opacity?: number;
}

export function lineMaterial(style: LineStyle): LineMaterial {
  const material = new LineMaterial({
    linewidth: style.width,
    worldUnits: false,
    dashed: style.dash !== undefined,
    dashSize: style.dash?.size ?? 1,
    gapSize: style.dash?.gap ?? 1,
    transparent: (style.opacity ?? 1) < 1,
    opacity: style.opacity ?? 1,
  });
  material.resolution.set(window.innerWidth, window.innerHeight); // the stage keeps it current
  return themed(material, { color: style.color });
}

/** One straight segment a → b, updated in place (dash distances too, for a dashed one). */
export class Segment {
  readonly line: Line2;
  private readonly array: Float32Array;
  private readonly attribute: InterleavedBufferAttribute;
  private readonly distances: InterleavedBufferAttribute | null = null;

  constructor(style: LineStyle) {
    const geometry = new LineGeometry();
    geometry.setPositions([0, 0, 0, 0, 0, 1]);
    this.line = new Line2(geometry, lineMaterial(style));
    this.attribute = geometry.getAttribute("instanceStart") as InterleavedBufferAttribute;
    this.array = this.attribute.data.array as Float32Array;
    if (style.dash) {
      this.line.computeLineDistances(); // makes the distance buffer once; set() rewrites it
      this.distances = geometry.getAttribute("instanceDistanceStart") as InterleavedBufferAttribute;
    }
    this.line.frustumCulled = false;
  }

  set(a: Vector3, b: Vector3): void {
    const s = this.array;
    s[0] = a.x;
    s[1] = a.y;
    s[2] = a.z;
    s[3] = b.x;
    s[4] = b.y;
    s[5] = b.z;
    this.attribute.data.needsUpdate = true;
    if (this.distances) {
      const d = this.distances.data.array as Float32Array;
      d[0] = 0;
      d[1] = a.distanceTo(b);
      this.distances.data.needsUpdate = true;
    }
  }

  /** The segment's ends as last set. */
  ends(): { from: [number, number, number]; to: [number, number, number] } {
    const s = this.array;
    return { from: [s[0]!, s[1]!, s[2]!], to: [s[3]!, s[4]!, s[5]!] };
  }

  get material(): LineMaterial {
    return this.line.material;
  }
}

const Y = new Vector3(0, 1, 0);
const HEAD_LENGTH_PX = 16;
const HEAD_RADIUS_PX = 6;

/**
 * An arrow from → to: a thick shaft and a cone head whose size is fixed in screen pixels (at
 * most 45 % of the arrow). `insetPx` stops the head short of the tip, so a handle sphere drawn
 * at the tip does not hide it.
 */
export class Arrow {
  readonly group = new Group();
  readonly shaft: Segment;
  readonly head: Mesh<ConeGeometry, MeshBasicMaterial>;
  readonly from = new Vector3();
  readonly to = new Vector3();
  insetPx = 0;
  private readonly dir = new Vector3();
  private readonly tip = new Vector3();
  private readonly base = new Vector3();
  private readonly q = new Quaternion();

  constructor(style: LineStyle, insetPx = 0) {
    this.shaft = new Segment(style);
    const cone = new ConeGeometry(1, 1, 20);
    cone.translate(0, -0.5, 0); // tip at the origin, base at y = −1
    this.head = new Mesh(cone, themed(new MeshBasicMaterial(), { color: style.color }));
    this.head.frustumCulled = false;
    this.insetPx = insetPx;
    this.group.add(this.shaft.line, this.head);
  }

  set(from: Vector3, to: Vector3): void {
    this.from.copy(from);
    this.to.copy(to);
  }

  /** Place shaft and head for the current camera (called from the stage's layout hook). */
  layout(stage: Stage): void {
    const length = this.dir.subVectors(this.to, this.from).length();
    if (!(length > 1e-12) || !this.group.visible) {
      this.head.visible = false;
      this.shaft.set(this.from, this.to);
      return;
    }
    this.dir.divideScalar(length);
    const wpp = stage.worldPerPixelAt(this.to);
    const inset = Math.min(this.insetPx * wpp, 0.3 * length);
    const headLength = Math.min(HEAD_LENGTH_PX * wpp, 0.45 * (length - inset));
    const headRadius = headLength * (HEAD_RADIUS_PX / HEAD_LENGTH_PX);
    this.tip.copy(this.to).addScaledVector(this.dir, -inset);
    this.base.copy(this.tip).addScaledVector(this.dir, -headLength * 0.9);
    this.head.visible = true;
    this.head.position.copy(this.tip);
    this.head.quaternion.copy(this.q.setFromUnitVectors(Y, this.dir));
    this.head.scale.set(headRadius, headLength, headRadius);
    this.shaft.set(this.from, this.base);
  }

  setOpacity(opacity: number): void {
    for (const m of [this.shaft.material, this.head.material]) {
      m.transparent = opacity < 1;
      m.opacity = opacity;
    }
  }
}
