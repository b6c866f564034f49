// Solid mode's drawing: the mesh Python holds (translucent faces and their edges), every crossing
// of the line P + αr with it, numbered in α order (entering and leaving in two colours, those
// behind P faint), and the voxel grid as one geometry of squares.
import {
  Box3,
  BufferAttribute,
  BufferGeometry,
  DoubleSide,
  EdgesGeometry,
  Group,
  Line,
  LineBasicMaterial,
  LineDashedMaterial,
  LineSegments,
  Mesh,
  MeshBasicMaterial,
  MeshLambertMaterial,
  PlaneGeometry,
  Sphere,
  SphereGeometry,
  Vector3,
  WireframeGeometry,
} from "three";
import type { CSS2DObject } from "three/addons/renderers/CSS2DRenderer.js";
import { cutFaces, type CrossingsAnswer, type MeshClosestAnswer, type MeshData, type VoxelGrid } from "../state/solid";
import { DrawCopier } from "./draw-copy";
import { makeLabel } from "./labels";
import type { Stage } from "./stage";
import { themed } from "./theme";
import type { VoxelBuilt, VoxelCounts } from "./voxel-build";
import { VoxelBuilder } from "./voxel-builder";
import { squareArrays, squareGeometry } from "./voxel-geometry";

/** Meshes up to this many faces show every triangle's edges; larger ones only their creases. */
const ALL_EDGES_UP_TO = 4000;
/** Finding creases takes the main thread about a second per million faces: larger meshes get none. */
const CREASES_UP_TO = 200_000;
const MARK_PX = 6;
const BEHIND_OPACITY = 0.3;
/** A voxel is drawn this much smaller than its cell, so neighbours show a gap. */
const VOXEL_FILL = 0.9;

export interface SolidViewOptions {
  /** The most faces drawn as they are; a larger mesh is drawn from a simplified copy. */
  faceLimit: number;
  /** The most filled cells drawn one by one; a fuller grid is drawn as its shell. */
  cellLimit: number;
  /** Where the line saying a copy is drawn goes (the stage's overlay). */
  noteRoot: HTMLElement;
  /** Asks for a frame: a copy arrives between frames. */
  redraw: () => void;
}

export class SolidView {
  readonly group = new Group();
  private readonly copier = new DrawCopier();
  private readonly note: HTMLElement;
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
  private readonly sliceMaterial = themed(
    new MeshBasicMaterial({ transparent: true, opacity: 0.18, side: DoubleSide, depthWrite: false }),
    { color: "voxel" },
  );
  private readonly voxelBuilder = new VoxelBuilder();
  private voxels: Mesh | null = null;
  /** How many squares and cells lie below each layer: every cell's six, or a full grid's shell. */
  private voxelCounts: VoxelCounts | null = null;
  private wantedSlice: number | null = null;
  private cap: Mesh | null = null;
  private drawnCells = 0;
  private drawnSquares = 0;
  private slicePlane: Mesh | null = null;
  private shownSlice: number | null | undefined = undefined;
  private shownMesh: MeshData | null = null;
  private shownGrid: VoxelGrid | null = null;
  private marks: { mesh: Mesh; label: CSS2DObject; point: Vector3 }[] = [];
  private readonly marksGroup = new Group();
  private readonly closestGroup = new Group();
  private readonly closestPoint = new Vector3();
  private readonly closestMark = new Mesh(
    new SphereGeometry(1, 16, 12),
    themed(new MeshBasicMaterial({ depthTest: false }), { color: "point" }),
  );
  private readonly closestLine = new Line(
    new BufferGeometry().setAttribute("position", new BufferAttribute(new Float32Array(6), 3)),
    themed(new LineDashedMaterial({ dashSize: 0.08, gapSize: 0.05, depthTest: false }), { color: "point" }),
  );
  private readonly closestLabel = makeLabel("nearest", { color: "point", symbol: false, className: "rt-label--ne" });

  constructor(private readonly options: SolidViewOptions) {
    this.note = document.createElement("p");
    this.note.className = "rt-solid-drawn";
    this.note.dataset.testid = "solid-drawn";
    this.note.hidden = true;
    options.noteRoot.append(this.note);
    this.group.name = "solid";
    this.marksGroup.name = "solid-crossings";
    this.group.add(this.marksGroup);
    this.closestGroup.name = "solid-closest";
    this.closestMark.renderOrder = this.closestLine.renderOrder = 12;
    this.closestLabel.center.set(0, 1);
    this.closestGroup.add(this.closestLine, this.closestMark, this.closestLabel);
    this.closestGroup.visible = false;
    this.group.add(this.closestGroup);
  }

  /** Draws `mesh` (only when it changed: a new geometry is built once per mesh). */
  setMesh(mesh: MeshData | null): void {
    if (mesh === this.shownMesh) return;
    this.shownMesh = mesh;
    this.copier.cancel();
    delete this.note.dataset.faces;
    delete this.note.dataset.final;
    this.say("");
    for (const old of [this.faces, this.edges]) {
      if (!old) continue;
      this.group.remove(old);
      old.geometry.dispose();
    }
    this.faces = this.edges = null;
    if (!mesh) return;
    const faces = mesh.indices.length / 3;
    const geometry = new BufferGeometry();
    geometry.setAttribute("position", new BufferAttribute(mesh.positions, 3));
    this.faces = new Mesh(geometry, this.faceMaterial);
    this.faces.name = "solid-faces";
    this.faces.renderOrder = 2;
    this.group.add(this.faces);
    if (faces > this.options.faceLimit) {
      this.faces.visible = false; // (unindexed, its positions would draw as stray triangles)
      this.drawCopy(mesh, this.faces);
      return;
    }
    geometry.setIndex(new BufferAttribute(mesh.indices, 1));
    geometry.computeVertexNormals();
    if (faces > CREASES_UP_TO) return;
    const lines = faces <= ALL_EDGES_UP_TO ? new WireframeGeometry(geometry) : new EdgesGeometry(geometry, 20);
    this.edges = new LineSegments(lines, this.edgeMaterial);
    this.edges.name = "solid-edges";
    this.group.add(this.edges);
  }

  /** Faces drawn of the shown mesh (fewer than it has while a simplified copy stands in). */
  get drawnFaces(): number {
    const index = this.faces?.geometry.getIndex();
    return index ? index.count / 3 : 0;
  }

  private drawCopy(mesh: MeshData, drawing: Mesh): void {
    const faces = mesh.indices.length / 3;
    const all = faces.toLocaleString("en-US");
    this.say(`Drawing a simplified copy of the ${all} triangles…`);
    this.copier.request(
      mesh.positions,
      mesh.indices,
      this.options.faceLimit,
      ({ indices, normals, final }) => {
        // A new geometry for each copy: the one before frees its GPU buffers.
        const copy = new BufferGeometry();
        copy.setAttribute("position", new BufferAttribute(mesh.positions, 3));
        copy.setAttribute("normal", new BufferAttribute(normals, 3));
        copy.setIndex(new BufferAttribute(indices, 1));
        // Culling's bounds from the mesh's own (three would loop over every vertex for them).
        copy.boundingBox = new Box3(new Vector3(...mesh.bounds[0]), new Vector3(...mesh.bounds[1]));
        copy.boundingSphere = copy.boundingBox.getBoundingSphere(new Sphere());
        drawing.geometry.dispose();
        drawing.geometry = copy;
        drawing.visible = true;
        this.note.dataset.faces = String(indices.length / 3);
        this.note.dataset.final = String(final);
        this.say(
          `Drawn from ${(indices.length / 3).toLocaleString("en-US")} of ${all} triangles, to keep the view ` +
            "quick; every crossing, voxel and distance uses all of them.",
        );
        this.options.redraw();
      },
      () => {
        // No worker here: draw it whole, slow as that is.
        drawing.geometry.setIndex(new BufferAttribute(mesh.indices, 1));
        drawing.geometry.computeVertexNormals();
        drawing.visible = true;
        this.say("");
        this.options.redraw();
      },
    );
  }

  /** Shows or hides the whole drawing (solid mode on or off). */
  setShown(on: boolean): void {
    this.group.visible = on;
    this.note.hidden = !on || this.note.textContent === "";
  }

  private say(text: string): void {
    this.note.textContent = text;
    this.note.hidden = text === "" || !this.group.visible;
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

  /**
   * Draws the filled cells of `grid` as one geometry of squares ordered by z layer, so a slice
   * below layer `slice` (null: none) only changes how much of it is drawn. Each cell is a box; a
   * grid too full for that is drawn as its shell, and a cut through it gets the faces it
   * uncovers, with a translucent plane where it cuts. A new grid's squares are built in a worker
   * and drawn when they arrive.
   */
  setVoxels(grid: VoxelGrid | null, slice: number | null = null): void {
    this.wantedSlice = slice;
    if (grid !== this.shownGrid) {
      this.shownGrid = grid;
      this.removeVoxels();
      this.voxelBuilder.cancel();
      if (grid && grid.filled > 0)
        this.voxelBuilder.request(grid, this.options.cellLimit, VOXEL_FILL, (built) => this.showVoxels(grid, built));
      return;
    }
    this.showSlice();
  }

  private showVoxels(grid: VoxelGrid, { counts, arrays }: VoxelBuilt): void {
    if (grid !== this.shownGrid) return;
    this.voxels = this.squares(grid, squareGeometry(grid, arrays), "voxels");
    this.voxelCounts = counts;
    this.group.add(this.voxels);
    this.showSlice();
    this.options.redraw();
  }

  private showSlice(): void {
    const grid = this.shownGrid;
    const counts = this.voxelCounts;
    const slice = this.wantedSlice;
    if (!grid || !this.voxels || !counts || slice === this.shownSlice) return;
    this.shownSlice = slice;
    this.dropCap();
    const nz = grid.shape[2];
    const k = slice ?? nz;
    this.drawnSquares = counts.start[k]!;
    this.drawnCells = counts.cells[k]!;
    this.voxels.geometry.setDrawRange(0, 6 * this.drawnSquares);
    if (slice === null) return;
    if (counts.shellOnly && k > 0) {
      const cut = cutFaces(grid, k);
      this.cap = this.squares(grid, squareGeometry(grid, squareArrays(grid, cut.faces, VOXEL_FILL)), "voxel-cap");
      this.drawnCells += cut.newCells;
      this.drawnSquares += cut.faces.length / 4;
      this.group.add(this.cap);
    }
    const [lo, hi] = grid.bounds;
    const plane = new Mesh(new PlaneGeometry(hi[0] - lo[0], hi[1] - lo[1]), this.sliceMaterial);
    plane.name = "voxel-slice";
    plane.position.set((lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, lo[2] + (k * (hi[2] - lo[2])) / nz);
    this.slicePlane = plane;
    this.group.add(plane);
  }

  private squares(grid: VoxelGrid, geometry: BufferGeometry, name: string): Mesh {
    const mesh = new Mesh(geometry, this.voxelMaterial);
    mesh.name = name;
    mesh.position.fromArray(grid.bounds[0]);
    return mesh;
  }

  private removeVoxels(): void {
    this.dropCap();
    if (this.voxels) {
      this.group.remove(this.voxels);
      this.voxels.geometry.dispose();
    }
    this.voxels = null;
    this.voxelCounts = null;
    this.shownSlice = undefined;
    this.drawnCells = this.drawnSquares = 0;
  }

  private dropCap(): void {
    if (this.cap) {
      this.group.remove(this.cap);
      this.cap.geometry.dispose();
    }
    if (this.slicePlane) {
      this.group.remove(this.slicePlane);
      this.slicePlane.geometry.dispose();
    }
    this.cap = null;
    this.slicePlane = null;
  }

  /** The surface point nearest to P and the segment from P to it (null: none). */
  setClosest(answer: MeshClosestAnswer | null): void {
    this.closestGroup.visible = answer !== null;
    if (!answer) return;
    this.closestPoint.copy(new Vector3().fromArray(answer.point));
    this.closestMark.position.copy(this.closestPoint);
    this.closestLabel.position.copy(this.closestPoint);
    const line = this.closestLine.geometry.getAttribute("position") as BufferAttribute;
    line.setXYZ(0, ...answer.P);
    line.setXYZ(1, ...answer.point);
    line.needsUpdate = true;
    this.closestLine.geometry.computeBoundingSphere();
    this.closestLine.computeLineDistances();
  }

  /** How many voxels are drawn, whole or by their faces (the page tests read it). */
  get voxelCount(): number {
    return this.drawnCells;
  }

  /** How many triangles the voxels cost the rasteriser (a box has 12, a face 2). */
  get voxelTriangles(): number {
    return 2 * this.drawnSquares;
  }

  layout(stage: Stage): void {
    if (!this.group.visible) return;
    for (const { mesh, point } of this.marks) mesh.scale.setScalar(MARK_PX * stage.worldPerPixelAt(point));
    if (this.closestGroup.visible) this.closestMark.scale.setScalar(MARK_PX * stage.worldPerPixelAt(this.closestPoint));
  }

  dispose(): void {
    this.setMesh(null);
    this.copier.dispose();
    this.note.remove();
    this.setCrossings(null, false);
    this.setVoxels(null);
    this.voxelBuilder.dispose();
    this.markGeometry.dispose();
    this.closestMark.geometry.dispose();
    this.closestLine.geometry.dispose();
    this.closestLabel.element.remove();
  }
}
