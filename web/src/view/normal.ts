// The normal n = e12 × e13, drawn from the triangle's centroid at a readable length.
// Display only (the direction of the face); the answer itself comes from Python.
import { Group, Vector2, Vector3 } from "three";
import type { Scene } from "../state/scene";
import { Arrow } from "./lines";
import { makeLabel, placeAway } from "./labels";
import type { LabelEntry } from "./label-layout";
import { cross, normalDisplayLength, sub } from "./math";
import type { Stage } from "./stage";

/** n's label hides when n is within about 18° of the line of sight, or shorter than this on screen. */
const END_ON_COS = 0.95;
const MIN_SCREEN_PX = 14;

export class NormalView {
  readonly group = new Group();
  private readonly arrow = new Arrow({ color: "n", width: 3.5 });
  private readonly label = makeLabel("n", { color: "n" });
  private readonly from = new Vector3();
  private readonly to = new Vector3();
  private readonly unit = new Vector3();
  private readonly look = new Vector3();
  private readonly a = new Vector2();
  private readonly b = new Vector2();

  labelEntries(): LabelEntry[] {
    return [{ label: this.label, anchor: this.to, clear: () => 4 }];
  }

  constructor() {
    this.group.name = "normal";
    this.group.add(this.arrow.group, this.label);
  }

  update(scene: Scene): void {
    const e12 = sub(scene.v2, scene.v1);
    const e13 = sub(scene.v3, scene.v1);
    const n = cross(e12, e13);
    const length = normalDisplayLength(n, e12, e13);
    this.group.visible = length > 0; // a degenerate triangle has no normal to show
    if (!this.group.visible) return;
    this.from.fromArray(scene.v1).add(this.to.fromArray(scene.v2)).add(this.to.fromArray(scene.v3)).divideScalar(3);
    this.unit.fromArray(n).normalize();
    this.to.copy(this.from).addScaledVector(this.unit, length);
    this.arrow.set(this.from, this.to);
  }

  layout(stage: Stage): void {
    if (!this.group.visible) return;
    this.arrow.layout(stage);
    // Seen (nearly) end-on, the arrow is a dot under its own head: its label would only crowd.
    stage.camera.getWorldDirection(this.look);
    const endOn = Math.abs(this.look.dot(this.unit)) > END_ON_COS;
    const short = stage.toScreen(this.from, this.a).distanceTo(stage.toScreen(this.to, this.b)) < MIN_SCREEN_PX;
    this.label.visible = !endOn && !short;
    placeAway(this.label, this.to, this.from, 12, stage);
  }
}
