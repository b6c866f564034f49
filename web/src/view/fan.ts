// The ray fan (mode=fan): every crossing Python found, as one THREE.Points cloud, coloured by
// the lecture's test: hits on the triangle, misses on its plane by which test failed first
// (u < 0, v < 0, u + v > 1). Crossings behind P are drawn fainter. The buffers grow to the
// largest fan seen and are reused, so a drag allocates nothing on the GPU side.
import { BufferAttribute, BufferGeometry, Color, Group, Points, PointsMaterial } from "three";
import type { FanResult } from "../state/fan";
import { colorOf, type ColorName, type ThemeName } from "../state/palette";

import { FAN_COLORS } from "./fan-legend";

export { FAN_COLORS };
const STALE_OPACITY = 0.35;

class Cloud {
  readonly geometry = new BufferGeometry();
  readonly material: PointsMaterial;
  readonly points: Points;
  private capacity = 0;

  constructor(size: number, opacity: number) {
    this.material = new PointsMaterial({
      size,
      sizeAttenuation: false,
      vertexColors: true,
      transparent: true,
      opacity,
    });
    this.points = new Points(this.geometry, this.material);
    this.points.frustumCulled = false; // the cloud changes every frame; skip bounding spheres
    this.points.renderOrder = 5;
  }

  /** Room for n points; reallocates only when the fan grows beyond any seen before. */
  reserve(n: number): { position: Float32Array; color: Float32Array } {
    if (n > this.capacity) {
      this.capacity = n;
      this.geometry.setAttribute("position", new BufferAttribute(new Float32Array(3 * n), 3));
      this.geometry.setAttribute("color", new BufferAttribute(new Float32Array(3 * n), 3));
    }
    return {
      position: this.geometry.getAttribute("position").array as Float32Array,
      color: this.geometry.getAttribute("color").array as Float32Array,
    };
  }

  commit(n: number): void {
    this.geometry.setDrawRange(0, n);
    if (this.capacity === 0) return;
    for (const name of ["position", "color"]) {
      const attribute = this.geometry.getAttribute(name) as BufferAttribute;
      attribute.clearUpdateRanges();
      attribute.addUpdateRange(0, 3 * n);
      attribute.needsUpdate = true;
    }
  }

  dispose(): void {
    this.geometry.dispose();
    this.material.dispose();
  }
}

/** The points are coloured per vertex, so a new theme rewrites their colours (setTheme). */
export class FanView {
  readonly group = new Group();
  private readonly ahead = new Cloud(4, 1);
  private readonly behind = new Cloud(3, 0.3);
  private readonly rgb = FAN_COLORS.map((token) => new Color(colorOf("light", token)));
  private last: [FanResult | null, boolean] | null = null;

  constructor() {
    this.group.name = "fan";
    this.group.add(this.ahead.points, this.behind.points);
    this.group.visible = false;
  }

  setTheme(theme: ThemeName): void {
    FAN_COLORS.forEach((token, i) => this.rgb[i]!.set(colorOf(theme, token)));
    if (this.last) this.update(...this.last);
  }

  update(fan: FanResult | null, current: boolean): void {
    this.last = [fan, current];
    this.group.visible = fan !== null;
    if (!fan) return;
    const a = this.ahead.reserve(fan.count);
    const b = this.behind.reserve(fan.count);
    let na = 0;
    let nb = 0;
    for (let i = 0; i < fan.count; i++) {
      const color = this.rgb[fan.code[i]!];
      if (!color) continue; // parallel: no crossing
      const back = fan.behind[i] === 1;
      const target = back ? b : a;
      const k = back ? nb++ : na++;
      target.position[3 * k] = fan.point[3 * i]!;
      target.position[3 * k + 1] = fan.point[3 * i + 1]!;
      target.position[3 * k + 2] = fan.point[3 * i + 2]!;
      target.color[3 * k] = color.r;
      target.color[3 * k + 1] = color.g;
      target.color[3 * k + 2] = color.b;
    }
    this.ahead.commit(na);
    this.behind.commit(nb);
    this.ahead.material.opacity = current ? 1 : STALE_OPACITY;
  }

  dispose(): void {
    this.ahead.dispose();
    this.behind.dispose();
  }
}
