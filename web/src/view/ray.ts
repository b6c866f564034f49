// The ray p(α) = P + α r: solid for α ≥ 0 (a half-line from P), dashed for α < 0 so a crossing
// behind P stays visible, and the arrow r from P to the tip P + r.
import { Group, Vector3 } from "three";
import type { Scene } from "../state/scene";
import { Arrow, Segment } from "./lines";
import { makeLabel, placeBeside } from "./labels";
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
  private readonly arrow = new Arrow({ color: "r", width: 5 }, 10);
  private readonly rLabel = makeLabel("r", { color: "r" });
  private readonly pLabel = makeLabel("P", { color: "P" });
  private readonly P = new Vector3();
  private readonly tip = new Vector3();
  private readonly dir = new Vector3();
  private readonly far = new Vector3();

  constructor() {
    this.group.name = "ray";
    this.group.add(this.forward.line, this.backward.line, this.arrow.group, this.rLabel, this.pLabel);
  }

  /** Shows or hides the ray and r, keeping the label of P (distance mode draws r = n̂ instead). */
  showDirection(shown: boolean): void {
    for (const part of [this.forward.line, this.backward.line, this.arrow.group, this.rLabel]) part.visible = shown;
  }

  update(scene: Scene): void {
    this.P.fromArray(scene.P);
    this.dir.fromArray(scene.r);
    this.tip.copy(this.P).add(this.dir);
    this.dir.normalize();
    this.forward.set(this.P, this.far.copy(this.P).addScaledVector(this.dir, RAY_LENGTH));
    this.backward.set(this.P, this.far.copy(this.P).addScaledVector(this.dir, -RAY_LENGTH));
    this.arrow.set(this.P, this.tip);
  }

  layout(stage: Stage): void {
    this.arrow.layout(stage);
    // r beside the middle of its arrow; P beside P on the other side.
    placeBeside(this.rLabel, this.P, this.tip, 0.5, LABEL_GAP_PX, 1, stage);
    placeBeside(this.pLabel, this.P, this.tip, 0, LABEL_GAP_PX, -1, stage);
  }
}
