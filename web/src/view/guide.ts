// Drag guides: the world axis a constrained drag slides along, and a thin drop line from the
// dragged handle to the floor z = 0, so its height reads at a glance.
import { Group, Vector3 } from "three";
import { Segment } from "./lines";

const HALF_LENGTH = 400;

export class DragGuide {
  readonly group = new Group();
  // One neutral colour for all three axes: red/green/blue would read as the quantities e12, e13, p.
  private readonly axisLines = [0, 1, 2].map(() => new Segment({ color: "guide.axis", width: 1.5, opacity: 0.75 }));
  private readonly drop = new Segment({
    color: "guide.drop",
    width: 1.5,
    dash: { size: 0.06, gap: 0.05 },
    opacity: 0.7,
  });
  private readonly a = new Vector3();
  private readonly b = new Vector3();
  private readonly foot = new Vector3();

  constructor() {
    this.group.name = "drag-guide";
    this.axisLines.forEach((s, i) => (s.line.name = `guide-axis-${"xyz"[i]}`));
    this.drop.line.name = "guide-drop";
    for (const s of this.axisLines) {
      s.line.visible = false;
      this.group.add(s.line);
    }
    this.drop.line.visible = false;
    this.group.add(this.drop.line);
  }

  /** Show the line of world axis `axis` (0 x, 1 y, 2 z) through `through`, or hide all. */
  showAxis(axis: 0 | 1 | 2 | null, through?: Vector3): void {
    this.axisLines.forEach((segment, i) => {
      segment.line.visible = i === axis;
      if (i !== axis || !through) return;
      this.a.copy(through).setComponent(i, through.getComponent(i) - HALF_LENGTH);
      this.b.copy(through).setComponent(i, through.getComponent(i) + HALF_LENGTH);
      segment.set(this.a, this.b);
    });
  }

  /** Show the drop line from `point` to the floor, or hide it (null). */
  showDrop(point: Vector3 | null): void {
    this.drop.line.visible = point !== null && Math.abs(point.z) > 1e-9;
    if (!point || !this.drop.line.visible) return;
    this.drop.set(point, this.foot.set(point.x, point.y, 0));
  }
}
