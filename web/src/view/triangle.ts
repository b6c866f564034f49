// The triangle v1 v2 v3: a semi-transparent face, the edge vectors e12 = v2 − v1 and
// e13 = v3 − v1 as coloured arrows from v1, the third edge v2–v3, and the labels.
import { BufferAttribute, BufferGeometry, DoubleSide, Group, Mesh, MeshBasicMaterial, Vector3 } from "three";
import type { Scene } from "../state/scene";
import { Arrow, Segment } from "./lines";
import { makeLabel, placeAway } from "./labels";
import type { LabelEntry } from "./label-layout";
import type { Stage } from "./stage";
import { themed } from "./theme";

/** Screen gap between a vertex and its label, in CSS pixels. */
const LABEL_GAP_PX = 20;
/** Keep the edge arrows' heads clear of the vertex spheres. */
const HANDLE_INSET_PX = 9;

export class TriangleView {
  readonly group = new Group();
  private readonly positions = new Float32Array(9);
  private readonly faceGeometry = new BufferGeometry();
  private readonly face: Mesh<BufferGeometry, MeshBasicMaterial>;
  private readonly e12 = new Arrow({ color: "e12", width: 4 }, HANDLE_INSET_PX);
  private readonly e13 = new Arrow({ color: "e13", width: 4 }, HANDLE_INSET_PX);
  private readonly e23 = new Segment({ color: "triangle", width: 2.5 });
  private readonly v = [new Vector3(), new Vector3(), new Vector3()] as const;
  private readonly centroid = new Vector3();
  private readonly vertexLabels = ["1", "2", "3"].map((i) => makeLabel("v", { color: "triangle", sub: i }));
  private readonly e12Label = makeLabel("e", { color: "e12", sub: "12" });
  private readonly e13Label = makeLabel("e", { color: "e13", sub: "13" });
  private readonly mid = new Vector3();
  private readonly mid2 = new Vector3();

  constructor() {
    this.group.name = "triangle";
    this.faceGeometry.setAttribute("position", new BufferAttribute(this.positions, 3));
    this.face = new Mesh(
      this.faceGeometry,
      themed(
        new MeshBasicMaterial({
          transparent: true,
          opacity: 0.2,
          side: DoubleSide,
          depthWrite: false,
          polygonOffset: true, // the edges lie in the face: keep them on top
          polygonOffsetFactor: 1,
          polygonOffsetUnits: 1,
        }),
        { color: "triangle" },
      ),
    );
    this.face.frustumCulled = false;
    this.group.add(this.face, this.e23.line, this.e12.group, this.e13.group);
    this.group.add(...this.vertexLabels, this.e12Label, this.e13Label);
  }

  update(scene: Scene): void {
    const [v1, v2, v3] = this.v;
    v1.fromArray(scene.v1);
    v2.fromArray(scene.v2);
    v3.fromArray(scene.v3);
    v1.toArray(this.positions, 0);
    v2.toArray(this.positions, 3);
    v3.toArray(this.positions, 6);
    (this.faceGeometry.getAttribute("position") as BufferAttribute).needsUpdate = true;
    this.faceGeometry.computeBoundingSphere();
    this.centroid.copy(v1).add(v2).add(v3).divideScalar(3);
    this.e12.set(v1, v2);
    this.e13.set(v1, v3);
    this.e23.set(v2, v3);
  }

  /** The vertex labels (outside their spheres) and the edge labels, for the label layout. */
  labelEntries(handleRadius: (name: "v1" | "v2" | "v3") => number): LabelEntry[] {
    const names = ["v1", "v2", "v3"] as const;
    return [
      ...this.vertexLabels.map((label, i) => ({
        label,
        anchor: this.v[i]!,
        clear: () => handleRadius(names[i]!) + 3,
      })),
      { label: this.e12Label, anchor: this.mid, clear: () => 4 },
      { label: this.e13Label, anchor: this.mid2, clear: () => 4 },
    ];
  }

  layout(stage: Stage): void {
    this.e12.layout(stage);
    this.e13.layout(stage);
    // Vertex labels outward from the centroid, edge labels outward from the edge's middle.
    this.v.forEach((vertex, i) => placeAway(this.vertexLabels[i]!, vertex, this.centroid, LABEL_GAP_PX, stage));
    placeAway(this.e12Label, this.mid.addVectors(this.v[0], this.v[1]).multiplyScalar(0.5), this.centroid, 14, stage);
    placeAway(this.e13Label, this.mid2.addVectors(this.v[0], this.v[2]).multiplyScalar(0.5), this.centroid, 14, stage);
  }
}
