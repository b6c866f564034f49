// The walkthrough's barycentric step builds p = v1 + u e12 + v e13 in the view: an arrow from
// the origin to v1, then u·e12 from v1, then v·e13 from its tip, which ends at p. The numbers
// are Python's (the answer's scene, e12, e13, u, v), so the last tip is the reported point.
import { Group, Vector3 } from "three";
import type { Result } from "../state/result";
import type { Vec3 } from "../state/scene";
import { Arrow } from "./lines";
import type { Stage } from "./stage";

/** One drawn arrow of the construction, for the test hook. */
export interface BuiltArrow {
  name: "v1" | "u e12" | "v e13";
  from: Vec3;
  to: Vec3;
}

export class ConstructionView {
  readonly group = new Group();
  private readonly arrows = {
    v1: new Arrow({ color: "triangle", width: 2.5, dash: { size: 0.12, gap: 0.08 } }),
    "u e12": new Arrow({ color: "e12", width: 4 }),
    "v e13": new Arrow({ color: "e13", width: 4 }),
  };
  private shown = false;
  private built = false;

  constructor() {
    this.group.name = "construction";
    for (const [name, arrow] of Object.entries(this.arrows)) {
      arrow.group.name = `construction-${name.replace(" ", "-")}`;
      // They lie in the triangle's face: drawn over it, not fighting it for depth.
      for (const object of [arrow.shaft.line, arrow.head]) {
        object.renderOrder = 9;
        object.material.depthTest = false;
      }
      this.group.add(arrow.group);
    }
    this.group.visible = false;
  }

  /** Python's answer to build from: nothing is drawn while it has no u, v. */
  update(result: Result | null): void {
    const x = result?.ok ? result.intersect : null;
    this.built = x !== null && x.u !== null && x.v !== null;
    if (x && x.u !== null && x.v !== null && result?.ok) {
      const v1 = new Vector3(...result.scene.v1);
      const a = v1.clone().addScaledVector(new Vector3(...x.e12), x.u);
      const b = a.clone().addScaledVector(new Vector3(...x.e13), x.v);
      this.arrows.v1.set(new Vector3(0, 0, 0), v1);
      this.arrows["u e12"].set(v1, a);
      this.arrows["v e13"].set(a, b);
    }
    this.group.visible = this.shown && this.built;
  }

  setShown(shown: boolean): void {
    this.shown = shown;
    this.group.visible = shown && this.built;
  }

  layout(stage: Stage): void {
    if (!this.group.visible) return;
    for (const arrow of Object.values(this.arrows)) {
      // A zero step (u = 0, v = 0, or v1 at the origin) has no direction: nothing to draw.
      arrow.group.visible = arrow.from.distanceTo(arrow.to) > 1e-12;
      arrow.layout(stage);
    }
  }

  /** The arrows drawn now (empty while hidden). */
  drawn(): BuiltArrow[] {
    if (!this.group.visible) return [];
    return (Object.entries(this.arrows) as [BuiltArrow["name"], Arrow][]).map(([name, arrow]) => ({
      name,
      from: arrow.from.toArray() as Vec3,
      to: arrow.to.toArray() as Vec3,
    }));
  }
}
