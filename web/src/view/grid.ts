// The floor grid in the z = 0 plane and the x y z axes (neutral grey, so the quantity colours
// stay reserved for r, e12, e13, n, P and the crossing point).
import { AxesHelper, Color, Group, GridHelper, Vector3 } from "three";
import { makeLabel } from "./labels";

const GRID_SIZE = 10;
const AXIS_LENGTH = 3;

export function createGrid(): Group {
  const group = new Group();
  group.name = "grid";

  const grid = new GridHelper(GRID_SIZE, GRID_SIZE, "#94a3b8", "#dbe2ea");
  grid.rotation.x = Math.PI / 2; // GridHelper lies in x–z; z-up world wants x–y
  grid.renderOrder = -1;
  for (const m of [grid.material].flat()) m.depthWrite = false; // the floor never hides anything
  group.add(grid);

  const axes = new AxesHelper(AXIS_LENGTH);
  const grey = new Color("#64748b");
  axes.setColors(grey, grey, grey);
  group.add(axes);

  const tips: [string, Vector3][] = [
    ["x", new Vector3(AXIS_LENGTH + 0.2, 0, 0)],
    ["y", new Vector3(0, AXIS_LENGTH + 0.2, 0)],
    ["z", new Vector3(0, 0, AXIS_LENGTH + 0.2)],
  ];
  for (const [name, at] of tips) {
    const label = makeLabel(name, { color: "#475569", className: "rt-label--axis" });
    label.position.copy(at);
    group.add(label);
  }
  return group;
}
