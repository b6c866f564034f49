// What the voxel view draws for a grid: its squares by layer (state/solid.ts's voxelFaces) as the
// arrays of one geometry (./voxel-geometry.ts). The same function runs in ./voxel-worker.ts and,
// where no worker can run, on the main thread.
import { voxelFaces, type VoxelFaces, type VoxelGrid } from "../state/solid";
import { squareArrays, type SquareArrays } from "./voxel-geometry";

export interface VoxelBuildRequest {
  id: number;
  grid: VoxelGrid;
  /** Above this many filled cells only the shell is drawn. */
  allUpTo: number;
  /** A square's size, as a share of its cell's face. */
  fill: number;
}

/** The counts by layer (the squares themselves are in `arrays`). */
export type VoxelCounts = Omit<VoxelFaces, "faces">;

export interface VoxelBuilt {
  id: number;
  counts: VoxelCounts;
  arrays: SquareArrays;
}

export function buildVoxels({ id, grid, allUpTo, fill }: VoxelBuildRequest): VoxelBuilt {
  const { faces, ...counts } = voxelFaces(grid, allUpTo);
  return { id, counts, arrays: squareArrays(grid, faces, fill) };
}

/** The buffers to hand over rather than copy. */
export const builtBuffers = ({ counts, arrays }: VoxelBuilt): ArrayBuffer[] =>
  [counts.start, counts.cells, arrays.position, arrays.normal, arrays.index].map((a) => a.buffer as ArrayBuffer);
