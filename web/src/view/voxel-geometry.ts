// The voxel grid's squares as one indexed BufferGeometry. A software rasteriser (SwiftShader)
// draws a merged geometry about ten times faster than the same squares as instances: 31,000
// triangles took 45 ms a frame merged and 400 ms instanced, 125,000 took 130 ms and 1.5 s.
// The arrays are plain typed arrays, so a worker can write them (./voxel-worker.ts).
import { Box3, BufferAttribute, BufferGeometry, Sphere, Vector3 } from "three";
import type { VoxelGrid } from "../state/solid";

/** Four corners per square: positions, normals (int8, normalised) and two triangles' indices. */
export interface SquareArrays {
  position: Float32Array;
  normal: Int8Array;
  index: Uint32Array;
}

/**
 * The squares of `faces` ((i, j, k, direction) quadruples, directions as FACE_STEPS), each
 * `fill` the size of its cell's face and `fill` / 2 of a cell out from the centre, front side
 * outward. Positions are relative to the grid's low corner (the mesh is placed there), so
 * float32 keeps a cell's precision far from the origin.
 */
export function squareArrays(grid: VoxelGrid, faces: Int32Array, fill: number): SquareArrays {
  const n = faces.length / 4;
  const size = cellSize(grid);
  const half = size.map((s) => (s * fill) / 2);
  const position = new Float32Array(12 * n);
  const normal = new Int8Array(12 * n);
  const index = new Uint32Array(6 * n);
  for (let q = 0; q < n; q++) {
    const d = faces[4 * q + 3]!;
    const axis = d >> 1;
    const sign = d & 1 ? -1 : 1;
    // e_b × e_c = e_axis: the corners run counter-clockwise seen from +axis; swapped, from −axis.
    const b = (axis + 1) % 3;
    const c = (axis + 2) % 3;
    const x = sign > 0 ? b : c;
    const y = sign > 0 ? c : b;
    const at = 12 * q;
    for (let v = 0; v < 4; v++) {
      for (let a = 0; a < 3; a++) position[at + 3 * v + a] = (faces[4 * q + a]! + 0.5) * size[a]!;
      position[at + 3 * v + axis]! += sign * half[axis]!;
      position[at + 3 * v + x]! += (v === 1 || v === 2 ? 1 : -1) * half[x]!;
      position[at + 3 * v + y]! += (v >= 2 ? 1 : -1) * half[y]!;
      normal[at + 3 * v + axis] = 127 * sign;
    }
    const first = 4 * q;
    index[6 * q] = index[6 * q + 3] = first;
    index[6 * q + 1] = first + 1;
    index[6 * q + 2] = index[6 * q + 4] = first + 2;
    index[6 * q + 5] = first + 3;
  }
  return { position, normal, index };
}

/** The geometry of `arrays` (not copied), bounded by the grid's box. */
export function squareGeometry(grid: VoxelGrid, arrays: SquareArrays): BufferGeometry {
  const geometry = new BufferGeometry();
  geometry.setAttribute("position", new BufferAttribute(arrays.position, 3));
  geometry.setAttribute("normal", new BufferAttribute(arrays.normal, 3, true));
  geometry.setIndex(new BufferAttribute(arrays.index, 1));
  // No pass over a million vertices to find what the grid's box already says.
  const size = cellSize(grid);
  geometry.boundingBox = new Box3(new Vector3(), new Vector3(...size.map((s, a) => s * grid.shape[a]!)));
  geometry.boundingSphere = geometry.boundingBox.getBoundingSphere(new Sphere());
  return geometry;
}

function cellSize(grid: VoxelGrid): number[] {
  const [lo, hi] = grid.bounds;
  return [0, 1, 2].map((a) => (hi[a]! - lo[a]!) / grid.shape[a]!);
}
