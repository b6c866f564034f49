// The ray p(α) = P + α r: solid for α ≥ 0 (a half-line from P), thin and faint beyond the
// crossing with the plane (the ray goes on, through the plane), dashed for α < 0 so a crossing
// behind P stays visible, and the arrow r from P to the tip P + r.
import { Group, Vector3 } from "three";
import type { Scene, Vec3 } from "../state/scene";
import { Arrow, Segment } from "./lines";
import { makeLabel, placeBeside } from "./labels";
import type { LabelEntry } from "./label-layout";
import type { Stage } from "./stage";

/** "Infinite" in world units: far beyond any sensible scene, well inside the camera's far plane. */
const RAY_LENGTH = 400;
const LABEL_GAP_PX = 16;

export class RayView {
  readonly group = new Group();
  private readonly forward = new Segment({ color: "r", width: 2.5 });
  private readonly backward = new Segment({
    color: "r",
    width: 2,
    dash: { size: 0.12, gap: 0.09 },
    opacity: 0.75,
  });
  /** The ray beyond its crossing with the plane (α past Python's α). */
  private readonly after = new Segment({ color: "r", width: 1.5, opacity: 0.4 });
  private readonly arrow = new Arrow({ color: "r", width: 5 }, 10);
  private readonly rLabel = makeLabel("r", { color: "r" });
  private readonly pLabel = makeLabel("P", { color: "P" });
  private readonly P = new Vector3();
  private readonly tip = new Vector3();
  private readonly dir = new Vector3();
  private readonly far = new Vector3();
  private readonly cut = new Vector3();
  private readonly middle = new Vector3();
  private scene: Scene | null = null;
  /** Python's α of the crossing ahead of P, or null (none, behind P, or not to be shown). */
  private alpha: number | null = null;

  constructor() {
    this.group.name = "ray";
    this.forward.line.name = "ray-forward";
    this.after.line.name = "ray-after";
    this.backward.line.name = "ray-backward";
    this.group.add(this.forward.line, this.after.line, this.backward.line, this.arrow.group, this.rLabel, this.pLabel);
  }

  /** Shows or hides the ray and r, keeping the label of P (distance mode draws r = n̂ instead). */
  showDirection(shown: boolean): void {
    for (const part of [this.forward.line, this.backward.line, this.arrow.group, this.rLabel]) part.visible = shown;
    this.after.line.visible = shown && this.alpha !== null;
  }

  /** Where the ray crosses the plane ahead of P (Python's α), or null: the ray is drawn whole. */
  setCrossing(alpha: number | null): void {
    const a = alpha !== null && alpha > 0 && Number.isFinite(alpha) ? alpha : null;
    if (a === this.alpha) return;
    this.alpha = a;
    if (this.scene) this.update(this.scene);
  }

  /** The ray's segments now (world space), for the test hook. */
  segments(): { name: string; from: Vec3; to: Vec3 }[] {
    return [this.forward, this.after, this.backward]
      .filter((s) => s.line.visible)
      .map((s) => ({ name: s.line.name, ...s.ends() }));
  }

  update(scene: Scene): void {
    this.scene = scene;
    this.P.fromArray(scene.P);
    this.dir.fromArray(scene.r);
    this.tip.copy(this.P).add(this.dir);
    const length = this.dir.length();
    this.dir.normalize();
    this.far.copy(this.P).addScaledVector(this.dir, RAY_LENGTH);
    // Cut on the ray on screen at Python's α (while an answer is late it is the last one's α).
    const cutAt = this.alpha !== null && this.alpha * length < RAY_LENGTH ? this.alpha * length : null;
    if (cutAt === null) this.forward.set(this.P, this.far);
    else {
      this.cut.copy(this.P).addScaledVector(this.dir, cutAt);
      this.forward.set(this.P, this.cut);
      this.after.set(this.cut, this.far);
    }
    this.after.line.visible = cutAt !== null && this.forward.line.visible;
    this.backward.set(this.P, this.far.copy(this.P).addScaledVector(this.dir, -RAY_LENGTH));
    this.arrow.set(this.P, this.tip);
  }

  /** P's label (outside its sphere) and r's (beside its arrow), for the label layout. */
  labelEntries(handleRadius: (name: "P") => number): LabelEntry[] {
    return [
      { label: this.pLabel, anchor: this.P, clear: () => handleRadius("P") + 3 },
      { label: this.rLabel, anchor: this.middle, clear: () => 5 },
    ];
  }

  layout(stage: Stage): void {
    this.arrow.layout(stage);
    this.middle.addVectors(this.P, this.tip).multiplyScalar(0.5);
    // r beside the middle of its arrow; P beside P on the other side.
    placeBeside(this.rLabel, this.P, this.tip, 0.5, LABEL_GAP_PX, 1, stage);
    placeBeside(this.pLabel, this.P, this.tip, 0, LABEL_GAP_PX, -1, stage);
  }
}
