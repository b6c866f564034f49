// Distance mode (the lecture's last section), drawn from Python's closest_point only: the
// perpendicular from P along n̂ to its foot on the plane, and the segment from P to the
// closest point of the triangle (the foot itself when it is inside, else an edge or a vertex).
import { Group, Vector3 } from "three";
import type { Result } from "../state/result";
import { Segment } from "./lines";
import { makeLabel } from "./labels";
import type { LabelEntry } from "./label-layout";
import type { Stage } from "./stage";

export class DistanceView {
  readonly group = new Group();
  private readonly perpendicular = new Segment({ color: "n", width: 2.5, dash: { size: 0.08, gap: 0.06 } });
  private readonly shortest = new Segment({ color: "point", width: 4 });
  private readonly footLabel = makeLabel("foot", { color: "n", symbol: false });
  private readonly closestLabel = makeLabel("closest", {
    color: "point",
    symbol: false,
  });
  private readonly P = new Vector3();
  private readonly foot = new Vector3();
  private readonly closest = new Vector3();

  constructor() {
    this.group.name = "distance";
    this.group.add(this.perpendicular.line, this.shortest.line, this.footLabel, this.closestLabel);
    this.group.visible = false;
  }

  /** Shows Python's foot and closest point when `on` (distance mode) and the answer has them. */
  update(result: Result | null, on: boolean): void {
    const c = result?.ok ? result.closest : null;
    this.group.visible = on && c !== null && c.foot !== null && c.closest !== null;
    if (!this.group.visible || !c?.foot || !c.closest || !result) return;
    this.P.fromArray(result.scene.P);
    this.foot.fromArray(c.foot);
    this.closest.fromArray(c.closest);
    this.perpendicular.set(this.P, this.foot);
    this.shortest.set(this.P, this.closest);
    this.footLabel.position.copy(this.foot);
    this.closestLabel.position.copy(this.closest);
    // One label when the foot is the closest point (region "face").
    this.footLabel.visible = c.region !== "face";
  }

  /** "closest" first (it matters more), then "foot", both above right of their points. */
  labelEntries(): LabelEntry[] {
    return [
      { label: this.closestLabel, anchor: this.closest, clear: () => 6, direction: [1, -1] },
      { label: this.footLabel, anchor: this.foot, clear: () => 6, direction: [1, -1] },
    ];
  }

  layout(_stage: Stage): void {}
}
