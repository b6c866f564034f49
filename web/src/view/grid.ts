// The floor grid in the z = 0 plane and the x y z axes (neutral grey, so the quantity colours
// stay reserved for r, e12, e13, n, P and the crossing point). Lines as GridHelper and
// AxesHelper draw them, but one material per palette token, so they follow the theme.
import { BufferGeometry, Float32BufferAttribute, Group, LineBasicMaterial, LineSegments, Vector3 } from "three";
import type { ColorToken } from "../state/palette";
import { makeLabel } from "./labels";
import { themed } from "./theme";

const GRID_SIZE = 10;
const AXIS_LENGTH = 3;

function lines(name: string, positions: number[], token: ColorToken): LineSegments<BufferGeometry, LineBasicMaterial> {
  const geometry = new BufferGeometry();
  geometry.setAttribute("position", new Float32BufferAttribute(positions, 3));
  const material = themed(new LineBasicMaterial({ toneMapped: false }), { color: token });
  const segments = new LineSegments(geometry, material);
  segments.name = name;
  return segments;
}

export function createGrid(): Group {
  const group = new Group();
  group.name = "grid";

  // GridHelper's layout, in the x–y plane: the two lines through the origin are "major".
  const half = GRID_SIZE / 2;
  const major: number[] = [];
  const minor: number[] = [];
  for (let i = 0; i <= GRID_SIZE; i++) {
    const k = -half + i;
    (i === GRID_SIZE / 2 ? major : minor).push(-half, k, 0, half, k, 0, k, -half, 0, k, half, 0);
  }
  for (const floor of [lines("grid-major", major, "grid.major"), lines("grid-minor", minor, "grid.minor")]) {
    floor.renderOrder = -1;
    floor.material.depthWrite = false; // the floor never hides anything
    group.add(floor);
  }

  const L = AXIS_LENGTH;
  group.add(lines("axes", [0, 0, 0, L, 0, 0, 0, 0, 0, 0, L, 0, 0, 0, 0, 0, 0, L], "grid.axes"));

  const tips: [string, Vector3][] = [
    ["x", new Vector3(AXIS_LENGTH + 0.2, 0, 0)],
    ["y", new Vector3(0, AXIS_LENGTH + 0.2, 0)],
    ["z", new Vector3(0, 0, AXIS_LENGTH + 0.2)],
  ];
  for (const [name, at] of tips) {
    const label = makeLabel(name, { color: "page.muted", className: "rt-label--axis" });
    label.position.copy(at);
    group.add(label);
  }
  return group;
}
