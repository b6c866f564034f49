// The crossing point p, exactly as Python reported it (result.intersect.point): a ring that
// always faces the camera, filled when the point is inside the triangle, hollow when it is only
// on the triangle's plane, hollow and faint when it lies behind P (α < 0: the ray never gets
// there, only the line through P does). Dimmed while Python's answer is late for the scene on screen.
import { CircleGeometry, DoubleSide, Group, Mesh, MeshBasicMaterial, RingGeometry, Vector2, Vector3 } from "three";
import type { Result } from "../state/result";
import { makeLabel } from "./labels";
import type { LabelEntry } from "./label-layout";
import type { Stage } from "./stage";
import { themed } from "./theme";

const RING_RADIUS_PX = 11;
const STALE_OPACITY = 0.45;
const BEHIND_OPACITY = 0.35;

export class CrossingView {
  readonly group = new Group();
  private readonly ringMaterial = markerMaterial();
  private readonly dotMaterial = markerMaterial();
  private readonly ring = new Mesh(new RingGeometry(0.62, 1, 40), this.ringMaterial);
  private readonly dot = new Mesh(new CircleGeometry(0.4, 32), this.dotMaterial);
  private readonly label = makeLabel("p", { color: "point" });
  private readonly point = new Vector3();
  private readonly toCamera = new Vector3();
  private readonly screen = new Vector2();

  constructor() {
    this.group.name = "crossing";
    for (const mesh of [this.ring, this.dot]) {
      mesh.renderOrder = 10; // drawn last and on top: never hidden inside the face or a line
      mesh.frustumCulled = false;
    }
    this.group.add(this.ring, this.dot, this.label);
    this.group.visible = false;
  }

  /** Show Python's point if the answer has one; dim it while it is late (store.late). */
  update(result: Result | null, late: boolean): void {
    const point = result?.ok ? result.intersect.point : null;
    this.group.visible = point !== null;
    if (!result?.ok || point === null) return;
    this.point.fromArray(point);
    const behind = result.intersect.behind;
    this.dot.visible = result.intersect.status === "inside" && !behind;
    const opacity = (late ? STALE_OPACITY : 1) * (behind ? BEHIND_OPACITY : 1);
    this.group.userData.behind = behind;
    this.ringMaterial.opacity = opacity;
    this.dotMaterial.opacity = opacity;
    const stale = String(late);
    if (this.label.element.dataset.stale !== stale || this.label.element.dataset.behind !== String(behind)) {
      this.label.element.style.opacity = String(opacity);
      this.label.element.dataset.stale = stale;
      this.label.element.dataset.behind = String(behind);
    }
  }

  /** The label p, above and right of the ring, for the label layout. */
  labelEntries(): LabelEntry[] {
    return [{ label: this.label, anchor: this.point, clear: () => RING_RADIUS_PX + 2, direction: [1, -1] }];
  }

  /** The ring on screen (canvas CSS pixels), or null when it is not drawn. */
  ringOnScreen(stage: Stage): { x: number; y: number; r: number } | null {
    if (!this.group.visible) return null;
    const { x, y } = stage.toScreen(this.point, this.screen);
    return { x, y, r: RING_RADIUS_PX };
  }

  layout(stage: Stage): void {
    if (!this.group.visible) return;
    const size = RING_RADIUS_PX * stage.worldPerPixelAt(this.point);
    // A tiny step toward the camera keeps the flat marker in front of the face it lies on.
    this.toCamera
      .subVectors(stage.camera.position, this.point)
      .normalize()
      .multiplyScalar(size * 0.05);
    for (const mesh of [this.ring, this.dot]) {
      mesh.position.copy(this.point).add(this.toCamera);
      mesh.quaternion.copy(stage.camera.quaternion);
      mesh.scale.setScalar(size);
    }
    this.label.position.copy(this.point);
  }
}

function markerMaterial(): MeshBasicMaterial {
  const material = new MeshBasicMaterial({ transparent: true, depthTest: false, depthWrite: false, side: DoubleSide });
  return themed(material, { color: "point" });
}
