// The floor grid in the z = 0 plane (neutral grey, so the quantity colours stay reserved for r,
// e12, e13, n, P and the crossing point; the axes are view/axes.ts). Lines as GridHelper draws
// them, but one material per palette token, so they follow the theme.
import { BufferGeometry, Float32BufferAttribute, Group, LineBasicMaterial, LineSegments } from "three";
import type { ColorToken } from "../state/palette";
import { themed } from "./theme";

const GRID_SIZE = 10;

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

  return group;
}
