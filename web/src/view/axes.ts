// The x y z axes from the origin, long enough to reach past the scene, with a tick and a small
// number at each unit (every 2 or 5 units on a long axis) and the axis letters kept inside the
// view: a letter whose tip is off screen slides back along its axis to the view's edge.
// Geometry is rebuilt only when the axis lengths change.
import {
  BufferGeometry,
  Float32BufferAttribute,
  Group,
  LineBasicMaterial,
  LineSegments,
  Vector2,
  Vector3,
} from "three";
import type { CSS2DObject } from "three/addons/renderers/CSS2DRenderer.js";
import { HANDLE_NAMES, handlePosition, type Scene } from "../state/scene";
import { makeLabel } from "./labels";
import type { LabelEntry } from "./label-layout";
import type { Stage } from "./stage";
import { themed } from "./theme";

const MIN_LENGTH = 3;
const MAX_LENGTH = 60;
/** Ticks, as a fraction of a unit; in world units, so they shrink with the scene like the grid. */
const TICK = 0.06;
/** Keep letters this many CSS pixels inside the view's edge (more at the bottom: the hint and "Reset view"). */
const MARGIN_PX = 14;
const BOTTOM_PX = 48;
const SAMPLES = 16;

/** The length of each axis: past the scene's largest coordinate along it, at least 3 units. */
export function axisLengths(scene: Scene): [number, number, number] {
  const points = HANDLE_NAMES.map((name) => handlePosition(scene, name)).filter((p) => p.every(Number.isFinite));
  return [0, 1, 2].map((i) => {
    const top = Math.max(0, ...points.map((p) => p[i]!));
    return Math.min(MAX_LENGTH, Math.max(MIN_LENGTH, Math.ceil(top + 0.5)));
  }) as [number, number, number];
}

const tickStep = (length: number): number => (length > 24 ? 5 : length > 10 ? 2 : 1);

export class AxesView {
  readonly group = new Group();
  private readonly lines: LineSegments<BufferGeometry, LineBasicMaterial>;
  private readonly letters: CSS2DObject[];
  private ticks: CSS2DObject[] = [];
  private tickEntries: LabelEntry[] = [];
  private readonly anchors = [new Vector3(), new Vector3(), new Vector3()];
  private lengths: [number, number, number] = [0, 0, 0];
  private readonly tip = new Vector3();
  private readonly probe = new Vector3();
  private readonly screen = new Vector2();

  constructor() {
    this.group.name = "axes-group";
    this.lines = new LineSegments(
      new BufferGeometry(),
      themed(new LineBasicMaterial({ toneMapped: false }), { color: "grid.axes" }),
    );
    this.lines.name = "axes";
    this.letters = ["x", "y", "z"].map((name) => makeLabel(name, { color: "page.muted", className: "rt-label--axis" }));
    this.group.add(this.lines, ...this.letters);
  }

  update(scene: Scene): void {
    const lengths = axisLengths(scene);
    if (lengths.every((l, i) => l === this.lengths[i])) return;
    this.lengths = lengths;
    const positions: number[] = [];
    for (const t of this.ticks) this.group.remove(t);
    this.ticks = [];
    lengths.forEach((L, i) => {
      const end = [0, 0, 0];
      end[i] = L;
      positions.push(0, 0, 0, ...end);
      // Ticks across the axis: in the floor for x and y, along x for z.
      const across = i === 2 ? 0 : 1 - i;
      const step = tickStep(L);
      for (let k = step; k < L; k += step) {
        const a = [0, 0, 0];
        const b = [0, 0, 0];
        a[i] = b[i] = k;
        a[across] = -TICK;
        b[across] = TICK;
        positions.push(...a, ...b);
        const label = makeLabel(String(k), { color: "page.muted", symbol: false, className: "rt-label--tick" });
        const at = [0, 0, 0];
        at[i] = k;
        at[across] = -3 * TICK;
        label.position.set(at[0]!, at[1]!, at[2]!);
        label.userData.tick = true;
        this.ticks.push(label);
      }
    });
    this.group.add(...this.ticks);
    this.tickEntries = this.ticks.map((label) => ({
      label,
      anchor: label.position.clone(),
      clear: () => 0,
      atAnchor: true,
      minor: true,
    }));
    this.lines.geometry.setAttribute("position", new Float32BufferAttribute(positions, 3));
    this.lines.geometry.computeBoundingSphere();
  }

  /** The axis letters: at their place unless it is taken. */
  letterEntries(): LabelEntry[] {
    return this.letters.map((label, i) => ({ label, anchor: this.anchors[i]!, clear: () => 6, atAnchor: true }));
  }

  /** The tick numbers: hidden where they would cover something that matters. */
  tickLabels(): readonly LabelEntry[] {
    return this.tickEntries;
  }

  /** Each letter at its axis's tip, or slid back along the axis to stay inside the view. */
  layout(stage: Stage): void {
    const { width, height } = stage.size;
    const inside = (p: Vector3): boolean => {
      const view = this.probe.copy(p).applyMatrix4(stage.camera.matrixWorldInverse);
      if (view.z >= -stage.camera.near) return false;
      stage.toScreen(p, this.screen);
      const { x, y } = this.screen;
      return x >= MARGIN_PX && x <= width - MARGIN_PX && y >= MARGIN_PX && y <= height - BOTTOM_PX;
    };
    this.letters.forEach((letter, i) => {
      const L = this.lengths[i]! + 0.25;
      this.tip.set(0, 0, 0).setComponent(i, L);
      if (inside(this.tip)) {
        letter.position.copy(this.tip);
        this.anchors[i]!.copy(this.tip);
        return;
      }
      // The farthest sampled point of the axis still in the view, refined by bisection.
      const at = (t: number) => this.tip.set(0, 0, 0).setComponent(i, t);
      let lo = -1;
      for (let k = SAMPLES; k >= 0 && lo < 0; k--) if (inside(at((L * k) / SAMPLES))) lo = (L * k) / SAMPLES;
      if (lo < 0) {
        letter.position.set(0, 0, 0).setComponent(i, L); // none of it is in view
        this.anchors[i]!.copy(letter.position);
        return;
      }
      let hi = Math.min(L, lo + L / SAMPLES);
      for (let k = 0; k < 8; k++) {
        const mid = (lo + hi) / 2;
        if (inside(at(mid))) lo = mid;
        else hi = mid;
      }
      letter.position.set(0, 0, 0).setComponent(i, lo);
      this.anchors[i]!.copy(letter.position);
    });
  }
}
