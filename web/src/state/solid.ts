// Solid mode's data: the mesh Python holds, the ray's crossings with it, and its voxels.
// Python answers meshes and voxels as framed bytes (raytri.mesh_web: uint32 LE header length,
// JSON header, payload); decoding them is pure and unit-tested here.
import type { Vec3 } from "./scene";

/** One crossing of the line P + αr with a triangle of the mesh (raytri.mesh.Crossings). */
export interface MeshCrossing {
  triangle: number;
  alpha: number;
  u: number;
  v: number;
  point: Vec3;
  entering: boolean;
  /** On an edge or vertex of its triangle (shared with a neighbour). */
  boundary: boolean;
  /** Counted by the tie-break rule (a shared edge counts once). */
  counted: boolean;
  /** 1 ahead of P (α > 0), −1 behind, 0 at P. */
  ahead: number;
}

export interface CrossingsAnswer {
  P: Vec3;
  r: Vec3;
  count: number;
  naive_count: number;
  inside: boolean;
  on_surface: boolean;
  crossings: MeshCrossing[];
  seconds: number;
}

export interface MeshData {
  /** "cube" …, or "file" for the user's STL. */
  name: string;
  /** The file's name, for mesh=file. */
  file: string | null;
  positions: Float32Array;
  indices: Uint32Array;
  closed: boolean;
  bounds: [Vec3, Vec3];
}

export interface VoxelGrid {
  shape: [number, number, number];
  bounds: [Vec3, Vec3];
  filled: number;
  seconds: number;
  /** numpy.packbits of the C-order grid: (i, j, k) is bit (i·ny + j)·nz + k, MSB first. */
  bits: Uint8Array;
}

export interface SolidState {
  mesh: MeshData | null;
  /** What is being loaded, or null. */
  loading: string | null;
  /** Why the last load failed (the mesh on screen stays), or null. */
  error: string | null;
  crossings: CrossingsAnswer | null;
  voxels: VoxelGrid | null;
  /** A voxel grid of this many cells per axis is being made. */
  voxelizing: number | null;
  /** Count like the naive inclusive test (every boundary hit counts): for teaching. */
  naive: boolean;
}

export const EMPTY_SOLID: SolidState = {
  mesh: null,
  loading: null,
  error: null,
  crossings: null,
  voxels: null,
  voxelizing: null,
  naive: false,
};

export const VOXEL_MIN = 16;
export const VOXEL_MAX = 256;
export const VOXEL_DEFAULT = 32;

/** The built-in meshes by their link name, as raytri.shapes.BUILT_INS names them. */
export const BUILTIN_PYTHON_NAMES: Record<string, string> = {
  cube: "split-cube",
  torus: "torus",
  lprism: "l-prism",
};

/** Splits a framed answer into its JSON header and payload; throws on a malformed frame. */
export function decodeFrame(buffer: ArrayBuffer): { header: Record<string, unknown>; payload: Uint8Array } {
  if (buffer.byteLength < 4) throw new Error("the answer is shorter than its length field");
  const length = new DataView(buffer).getUint32(0, true);
  if (4 + length > buffer.byteLength) throw new Error("the answer's header runs past its end");
  const text = new TextDecoder().decode(new Uint8Array(buffer, 4, length));
  const header = JSON.parse(text) as unknown;
  if (typeof header !== "object" || header === null) throw new Error("the answer's header is not an object");
  return { header: header as Record<string, unknown>, payload: new Uint8Array(buffer, 4 + length) };
}

/** The voxel grid of a framed voxelize answer; throws with Python's message on failure. */
export function decodeVoxels(buffer: ArrayBuffer): VoxelGrid {
  const { header, payload } = decodeFrame(buffer);
  if (header.ok !== true) throw new Error(String(header.error ?? "Python could not voxelize the mesh"));
  const shape = header.shape as [number, number, number];
  const cells = shape[0] * shape[1] * shape[2];
  if (payload.byteLength !== Math.ceil(cells / 8)) throw new Error("the voxel grid has the wrong size");
  return {
    shape,
    bounds: header.bounds as [Vec3, Vec3],
    filled: Number(header.filled),
    seconds: Number(header.seconds),
    bits: payload,
  };
}

/** Whether cell (i, j, k) of the grid is filled. */
export const voxelFilled = (grid: VoxelGrid, i: number, j: number, k: number): boolean => {
  const bit = (i * grid.shape[1] + j) * grid.shape[2] + k;
  return (grid.bits[bit >> 3]! & (0x80 >> (bit & 7))) !== 0;
};

/** The indices of every filled cell, in C order (i slowest). */
export function filledCells(grid: VoxelGrid): [number, number, number][] {
  const [, ny, nz] = grid.shape;
  const cells: [number, number, number][] = [];
  const total = grid.shape[0] * ny * nz;
  for (let bit = 0; bit < total; bit++) {
    if ((grid.bits[bit >> 3]! & (0x80 >> (bit & 7))) === 0) continue;
    const k = bit % nz;
    const j = Math.floor(bit / nz) % ny;
    cells.push([Math.floor(bit / (nz * ny)), j, k]);
  }
  return cells;
}

/** The mesh of a framed mesh_bytes answer (float32 positions, then uint32 indices). */
export function decodeMesh(buffer: ArrayBuffer): { positions: Float32Array; indices: Uint32Array } {
  const { header, payload } = decodeFrame(buffer);
  if (header.ok !== true) throw new Error(String(header.error ?? "Python has no mesh"));
  const n = Number(header.vertices);
  const m = Number(header.faces);
  if (payload.byteLength !== n * 12 + m * 12) throw new Error("the mesh has the wrong size");
  // Copied: the payload starts at an offset that need not be 4-aligned.
  const bytes = payload.slice();
  return {
    positions: new Float32Array(bytes.buffer, 0, n * 3),
    indices: new Uint32Array(bytes.buffer, n * 12, m * 3),
  };
}

/** The crossings as the page counts them: Python's rule, or the naive inclusive test. */
export function crossingCount(answer: CrossingsAnswer, naive: boolean): { count: number; inside: boolean } {
  const count = naive ? answer.naive_count : answer.count;
  return { count, inside: naive ? count % 2 === 1 : answer.inside };
}

/** "P is inside: 3 crossings ahead (odd)". */
export function parityText(answer: CrossingsAnswer, naive: boolean): string {
  if (answer.on_surface && !naive) return "P is on the surface.";
  const { count, inside } = crossingCount(answer, naive);
  const noun = count === 1 ? "crossing" : "crossings";
  return `P is ${inside ? "inside" : "outside"}: ${count} ${noun} ahead (${count % 2 === 1 ? "odd" : "even"})`;
}
