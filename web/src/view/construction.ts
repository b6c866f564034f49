// The walkthrough's barycentric step builds p = v1 + u e12 + v e13 in the view: an arrow from
// the origin to v1, then u·e12 from v1, then v·e13 from its tip, which ends at p. The numbers
// are Python's (the answer's scene, e12, e13, u, v), so the last tip is the reported point.
import { Group, Vector3 } from "three";
import type { Result } from "../state/result";
import type { Vec3 } from "../state/scene";
import "./construction.css";
import { makeLabel, placeAway } from "./labels";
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
    // Wider than the triangle's edge arrows: u e12 lies on the edge e12 and must stand out of it.
    "u e12": new Arrow({ color: "e12", width: 8 }),
    "v e13": new Arrow({ color: "e13", width: 8 }),
  };
  private readonly labels = {
    "u e12": makeLabel("u e", { sub: "12", color: "e12", className: "rt-label--build" }),
    "v e13": makeLabel("v e", { sub: "13", color: "e13", className: "rt-label--build" }),
  };
  /** Each label's anchor (the arrow's middle) and the point it keeps away from. */
  private readonly anchors = {
    "u e12": [new Vector3(), new Vector3()],
    "v e13": [new Vector3(), new Vector3()],
  } as const;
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
    this.group.add(this.labels["u e12"], this.labels["v e13"]);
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
      // u e12 is labelled on the triangle's side of e12 (the edge's own label is outside), v e13
      // on the side away from the edge e13 it runs beside.
      const e12 = new Vector3(...x.e12);
      const e13 = new Vector3(...x.e13);
      const [uMid, uAway] = this.anchors["u e12"];
      uMid.copy(v1).addScaledVector(e12, x.u / 2);
      uAway.copy(uMid).addScaledVector(e13, -Math.sign(x.v || 1));
      const [vMid, vAway] = this.anchors["v e13"];
      vMid.copy(a).addScaledVector(e13, x.v / 2);
      vAway.copy(vMid).addScaledVector(e12, -Math.sign(x.u || 1));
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
    for (const name of ["u e12", "v e13"] as const) {
      const [mid, away] = this.anchors[name];
      this.labels[name].visible = this.arrows[name].group.visible;
      placeAway(this.labels[name], mid, away, 16, stage);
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
