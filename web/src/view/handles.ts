// The five draggable handles: spheres at v1, v2, v3, P and the ray's tip P + r. They keep a
// constant size on screen, are picked by screen distance (generous on touch), and grow when
// hovered or dragged. A handle locked by the embedding page wears a ring and a small padlock.
import {
  DoubleSide,
  Group,
  Mesh,
  MeshBasicMaterial,
  MeshStandardMaterial,
  RingGeometry,
  SphereGeometry,
  Vector2,
  Vector3,
} from "three";
import { CSS2DObject } from "three/addons/renderers/CSS2DRenderer.js";
import type { ColorToken } from "../state/palette";
import { HANDLE_NAMES, handlePosition, type HandleName, type Scene } from "../state/scene";
import type { Stage } from "./stage";
import { themed } from "./theme";

export const HANDLE_RADIUS_PX = 8;
const HIGHLIGHT_SCALE = 1.4;
/** Pick radius in CSS pixels around a handle's centre. */
export const PICK_RADIUS_PX = { mouse: 16, pen: 18, touch: 28 } as const;

const HANDLE_COLOR: Record<HandleName, ColorToken> = { v1: "triangle", v2: "triangle", v3: "triangle", P: "P", r: "r" };

export class HandlesView {
  readonly group = new Group();
  private readonly meshes = new Map<HandleName, Mesh<SphereGeometry, MeshStandardMaterial>>();
  private readonly positions = new Map<HandleName, Vector3>();
  private highlighted: HandleName | null = null;
  private readonly projected = new Vector3();
  private readonly inView = new Vector3();
  private readonly onScreen = new Vector2();
  /** A soft halo around the highlighted handle (also readable for the near-black P). */
  private readonly halo: Mesh<SphereGeometry, MeshBasicMaterial>;
  /** The locked marker of each handle: a ring facing the camera and a padlock (DOM) beside it. */
  private readonly locks = new Map<HandleName, { ring: Mesh<RingGeometry, MeshBasicMaterial>; badge: CSS2DObject }>();
  private locked: readonly HandleName[] = [];

  constructor() {
    this.group.name = "handles";
    const geometry = new SphereGeometry(1, 24, 16);
    for (const name of HANDLE_NAMES) {
      const material = themed(new MeshStandardMaterial({ roughness: 0.45, metalness: 0 }), {
        color: HANDLE_COLOR[name],
      });
      const mesh = new Mesh(geometry, material);
      mesh.name = `handle-${name}`;
      mesh.renderOrder = 5;
      this.meshes.set(name, mesh);
      this.positions.set(name, new Vector3());
      this.group.add(mesh);
    }
    this.halo = new Mesh(
      new SphereGeometry(1, 24, 16),
      themed(new MeshBasicMaterial({ transparent: true, opacity: 0.35, depthWrite: false }), { color: "scene.halo" }),
    );
    this.halo.visible = false;
    this.halo.renderOrder = 6;
    this.group.add(this.halo);
    const ringGeometry = new RingGeometry(1.45, 1.85, 40);
    for (const name of HANDLE_NAMES) {
      const ring = new Mesh(
        ringGeometry,
        themed(new MeshBasicMaterial({ side: DoubleSide, depthTest: false, transparent: true }), {
          color: "page.warn",
        }),
      );
      ring.name = `lock-${name}`;
      ring.renderOrder = 7;
      ring.visible = false;
      const element = document.createElement("div");
      element.className = "rt-lock";
      element.dataset.testid = `lock-${name}`;
      element.setAttribute("aria-hidden", "true");
      const badge = new CSS2DObject(element);
      badge.center.set(0.5, 0.5);
      badge.visible = false;
      this.locks.set(name, { ring, badge });
      this.group.add(ring, badge);
    }
  }

  /** Marks the locked handles (lock=… in the link). */
  setLocked(names: readonly HandleName[]): void {
    this.locked = names;
    this.showLocks();
  }

  private showLocks(): void {
    for (const [name, { ring, badge }] of this.locks) {
      const shown = this.locked.includes(name) && this.meshes.get(name)!.visible;
      ring.visible = badge.visible = shown;
      badge.element.hidden = !shown; // CSS2DRenderer hides it too, but only on its next render
    }
  }

  update(scene: Scene): void {
    for (const name of HANDLE_NAMES) {
      const p = this.positions.get(name)!.fromArray(handlePosition(scene, name));
      this.meshes.get(name)!.position.copy(p);
      const lock = this.locks.get(name)!;
      lock.ring.position.copy(p);
      lock.badge.position.copy(p);
    }
  }

  /** Hides a handle (and stops picking it): distance mode has no ray tip to drag. */
  setShown(name: HandleName, shown: boolean): void {
    this.meshes.get(name)!.visible = shown;
    this.showLocks();
  }

  /** Highlight one handle (hovered or dragged), or none. */
  highlight(name: HandleName | null): void {
    if (name === this.highlighted) return;
    this.highlighted = name;
    for (const [n, mesh] of this.meshes) {
      if (n === name) mesh.material.emissive.copy(mesh.material.color).multiplyScalar(0.5);
      else mesh.material.emissive.setRGB(0, 0, 0);
    }
    this.halo.visible = name !== null;
  }

  layout(stage: Stage): void {
    for (const [name, { ring }] of this.locks) {
      if (!ring.visible) continue;
      ring.quaternion.copy(stage.camera.quaternion); // faces the camera, a circle on screen
      ring.scale.setScalar(HANDLE_RADIUS_PX * stage.worldPerPixelAt(this.meshes.get(name)!.position));
    }
    for (const [name, mesh] of this.meshes) {
      const scale = name === this.highlighted ? HIGHLIGHT_SCALE : 1;
      mesh.scale.setScalar(HANDLE_RADIUS_PX * scale * stage.worldPerPixelAt(mesh.position));
      if (name === this.highlighted) {
        this.halo.position.copy(mesh.position);
        this.halo.scale.copy(mesh.scale).multiplyScalar(1.6);
      }
    }
  }

  /** A handle's radius on screen in CSS pixels, as last laid out (hover, presenter mode included). */
  radiusPx(stage: Stage, name: HandleName): number {
    const mesh = this.meshes.get(name)!;
    const wpp = stage.worldPerPixelAt(mesh.position);
    return wpp > 0 ? mesh.scale.x / wpp : HANDLE_RADIUS_PX;
  }

  /** The shown handles as circles in canvas CSS pixels (for the label layout). */
  circles(stage: Stage): { x: number; y: number; r: number }[] {
    const out: { x: number; y: number; r: number }[] = [];
    for (const [name, mesh] of this.meshes) {
      if (!mesh.visible || !mesh.parent?.visible) continue;
      const view = this.inView.copy(mesh.position).applyMatrix4(stage.camera.matrixWorldInverse);
      if (view.z >= -stage.camera.near) continue;
      const { x, y } = stage.toScreen(mesh.position, this.onScreen);
      out.push({ x, y, r: this.radiusPx(stage, name) });
    }
    return out;
  }

  /** Where a handle is, in world coordinates (the scene last drawn). */
  position(name: HandleName): Vector3 {
    return this.positions.get(name)!;
  }

  /**
   * The handle's centre in viewport CSS pixels (clientX/clientY), or null when it is behind the
   * camera. Reads the camera's current matrices.
   */
  screenPosition(stage: Stage, name: HandleName): { x: number; y: number } | null {
    const world = this.positions.get(name)!;
    stage.camera.updateMatrixWorld();
    if (this.inView.copy(world).applyMatrix4(stage.camera.matrixWorldInverse).z >= -stage.camera.near) return null;
    this.projected.copy(world).project(stage.camera);
    const rect = stage.canvas.getBoundingClientRect();
    return {
      x: rect.left + ((this.projected.x + 1) / 2) * rect.width,
      y: rect.top + ((1 - this.projected.y) / 2) * rect.height,
    };
  }

  /**
   * The handle under a pointer at (clientX, clientY): the nearest on screen within the pick
   * radius for this kind of pointer; among (nearly) equally near ones, the one nearest the camera.
   */
  pick(stage: Stage, clientX: number, clientY: number, pointerType: string): HandleName | null {
    const radius = PICK_RADIUS_PX[pointerType as keyof typeof PICK_RADIUS_PX] ?? PICK_RADIUS_PX.mouse;
    let best: HandleName | null = null;
    let bestScore = Infinity;
    for (const name of HANDLE_NAMES) {
      if (!this.meshes.get(name)!.visible) continue;
      const s = this.screenPosition(stage, name);
      if (!s) continue;
      const d = Math.hypot(s.x - clientX, s.y - clientY);
      if (d > radius) continue;
      // Screen distance first (rounded to 3 px so overlapping spheres tie), then depth.
      const depth = -this.inView.copy(this.positions.get(name)!).applyMatrix4(stage.camera.matrixWorldInverse).z;
      const score = Math.round(d / 3) * 1e6 + depth;
      if (score < bestScore) {
        bestScore = score;
        best = name;
      }
    }
    return best;
  }
}
