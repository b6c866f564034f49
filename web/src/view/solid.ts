// Solid mode's drawing: the mesh Python holds (translucent faces and their edges), every crossing
// of the line P + αr with it, numbered in α order (entering and leaving in two colours, those
// behind P faint), and the voxel grid as one InstancedMesh.
import {
  BoxGeometry,
  BufferAttribute,
  BufferGeometry,
  DoubleSide,
  EdgesGeometry,
  Group,
  InstancedMesh,
  LineBasicMaterial,
  LineSegments,
  Matrix4,
  Mesh,
  MeshBasicMaterial,
  MeshLambertMaterial,
  SphereGeometry,
  Vector3,
  WireframeGeometry,
} from "three";
import type { CSS2DObject } from "three/addons/renderers/CSS2DRenderer.js";
import { filledCells, type CrossingsAnswer, type MeshData, type VoxelGrid } from "../state/solid";
import { makeLabel } from "./labels";
import type { Stage } from "./stage";
import { themed } from "./theme";

/** Meshes up to this many faces show every triangle's edges; larger ones only their creases. */
const ALL_EDGES_UP_TO = 4000;
const MARK_PX = 6;
const BEHIND_OPACITY = 0.3;

export class SolidView {
  readonly group = new Group();
  private readonly faceMaterial = themed(
    new MeshLambertMaterial({ transparent: true, opacity: 0.22, side: DoubleSide, depthWrite: false }),
    { color: "solid" },
  );
  private readonly edgeMaterial = themed(new LineBasicMaterial({ transparent: true, opacity: 0.55 }), {
    color: "solid",
  });
  private readonly voxelMaterial = themed(new MeshLambertMaterial({ transparent: true, opacity: 0.85 }), {
    color: "voxel",
  });
  private readonly markGeometry = new SphereGeometry(1, 16, 12);
  private faces: Mesh | null = null;
  private edges: LineSegments | null = null;
  private voxels: InstancedMesh | null = null;
  private shownMesh: MeshData | null = null;
  private shownGrid: VoxelGrid | null = null;
  private marks: { mesh: Mesh; label: CSS2DObject; point: Vector3 }[] = [];
  private readonly marksGroup = new Group();

  constructor() {
    this.group.name = "solid";
    this.marksGroup.name = "solid-crossings";
    this.group.add(this.marksGroup);
  }

  /** Draws `mesh` (only when it changed: a new geometry is built once per mesh). */
  setMesh(mesh: MeshData | null): void {
    if (mesh === this.shownMesh) return;
    this.shownMesh = mesh;
    for (const old of [this.faces, this.edges]) {
      if (!old) continue;
      this.group.remove(old);
      old.geometry.dispose();
    }
    this.faces = this.edges = null;
    if (!mesh) return;
    const geometry = new BufferGeometry();
    geometry.setAttribute("position", new BufferAttribute(mesh.positions, 3));
    geometry.setIndex(new BufferAttribute(mesh.indices, 1));
    geometry.computeVertexNormals();
    this.faces = new Mesh(geometry, this.faceMaterial);
    this.faces.name = "solid-faces";
    this.faces.renderOrder = 2;
    const lines =
      mesh.indices.length / 3 <= ALL_EDGES_UP_TO ? new WireframeGeometry(geometry) : new EdgesGeometry(geometry, 20);
    this.edges = new LineSegments(lines, this.edgeMaterial);
    this.edges.name = "solid-edges";
    this.group.add(this.faces, this.edges);
  }

  /** Marks Python's crossings in α order; `naive` marks every boundary hit as counted. */
  setCrossings(answer: CrossingsAnswer | null, naive: boolean): void {
    for (const mark of this.marks) {
      this.marksGroup.remove(mark.mesh, mark.label);
      (mark.mesh.material as MeshBasicMaterial).dispose();
      mark.label.element.remove();
    }
    this.marks = [];
    if (!answer) return;
    answer.crossings.forEach((c, i) => {
      const token = c.entering ? "enter" : "leave";
      const behind = c.ahead < 0;
      const uncounted = !c.counted && !naive;
      const material = themed(
        new MeshBasicMaterial({
          transparent: true,
          opacity: behind ? BEHIND_OPACITY : uncounted ? 0.5 : 1,
          depthTest: false,
        }),
        { color: token },
      );
      const mesh = new Mesh(this.markGeometry, material);
      mesh.renderOrder = 11;
      mesh.name = `solid-crossing-${i + 1}`;
      const label = makeLabel(String(i + 1), { color: token, symbol: false, className: "rt-label--ne" });
      label.center.set(0, 1);
      label.element.dataset.crossing = String(i + 1);
      label.element.dataset.behind = String(behind);
      if (behind) label.element.style.opacity = String(BEHIND_OPACITY + 0.2);
      const point = new Vector3().fromArray(c.point);
      mesh.position.copy(point);
      label.position.copy(point);
      this.marksGroup.add(mesh, label);
      this.marks.push({ mesh, label, point });
    });
  }

  /** Draws the filled cells of `grid` as one InstancedMesh (null: none). */
  setVoxels(grid: VoxelGrid | null): void {
    if (grid === this.shownGrid) return;
    this.shownGrid = grid;
    if (this.voxels) {
      this.group.remove(this.voxels);
      this.voxels.geometry.dispose();
      this.voxels.dispose();
      this.voxels = null;
    }
    if (!grid || grid.filled === 0) return;
    const [lo, hi] = grid.bounds;
    const size = [0, 1, 2].map((a) => (hi[a]! - lo[a]!) / grid.shape[a]!) as [number, number, number];
    const cells = filledCells(grid);
    const box = new BoxGeometry(size[0] * 0.9, size[1] * 0.9, size[2] * 0.9);
    const voxels = new InstancedMesh(box, this.voxelMaterial, cells.length);
    voxels.name = "voxels";
    const m = new Matrix4();
    cells.forEach(([i, j, k], n) => {
      m.makeTranslation(lo[0] + (i + 0.5) * size[0], lo[1] + (j + 0.5) * size[1], lo[2] + (k + 0.5) * size[2]);
      voxels.setMatrixAt(n, m);
    });
    voxels.instanceMatrix.needsUpdate = true;
    this.voxels = voxels;
    this.group.add(voxels);
  }

  /** How many voxels are drawn (the page tests read it). */
  get voxelCount(): number {
    return this.voxels?.count ?? 0;
  }

  layout(stage: Stage): void {
    if (!this.group.visible) return;
    for (const { mesh, point } of this.marks) mesh.scale.setScalar(MARK_PX * stage.worldPerPixelAt(point));
  }

  dispose(): void {
    this.setMesh(null);
    this.setCrossings(null, false);
    this.setVoxels(null);
    this.markGeometry.dispose();
  }
}
