// Solid mode's data: the mesh Python holds, the ray's crossings with it, and its voxels.
// Python answers meshes and voxels as framed bytes (raytri.mesh_web: uint32 LE header length,
// JSON header, payload); decoding them is pure and unit-tested here.
import { displayNumber } from "./format";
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

/** The surface point nearest to P (raytri.mesh.MeshClosest.to_dict). */
export interface MeshClosestAnswer {
  P: Vec3;
  triangle: number;
  point: Vec3;
  distance: number;
  /** −distance when P is strictly inside. */
  signed_distance: number;
  inside: boolean;
  /** "face", an edge "e12" … or a vertex "v1" …: the part of the triangle that is nearest. */
  region: string;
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
  /** How much of it is made, 0 … 1. */
  voxelDone: number;
  /** The last voxelization was cancelled (the grid before it stays). */
  voxelCancelled: boolean;
  /** Only the cells with z index below this are drawn (a slice through the grid); null: all. */
  voxelSlice: number | null;
  closest: MeshClosestAnswer | null;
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
  voxelDone: 0,
  voxelCancelled: false,
  voxelSlice: null,
  closest: null,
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

/**
 * Above this many filled cells only the grid's outer shell is drawn (and the cut layer): each
 * cell drawn whole is six squares, 24 vertices, of one geometry.
 */
export const ALL_CELLS_UP_TO = 50_000;
/**
 * The same on a software rasteriser, where every triangle costs CPU time in every frame: the
 * bunny's 8,820 cells at 32³ are 105,840 triangles as boxes (0.35 s a frame on a slow 2-core
 * machine) and 14,000 as a shell.
 */
export const ALL_CELLS_UP_TO_SOFTWARE = 8_000;

/** A cell face's outward direction: 0 +x, 1 −x, 2 +y, 3 −y, 4 +z, 5 −z (axis d >> 1, sign by d & 1). */
export const FACE_STEPS: readonly (readonly [number, number, number])[] = [
  [1, 0, 0],
  [-1, 0, 0],
  [0, 1, 0],
  [0, -1, 0],
  [0, 0, 1],
  [0, 0, -1],
];

/** The squares to draw for a grid, by z layer, so a cut below layer k is the first start[k] of them. */
export interface VoxelFaces {
  /** (i, j, k, direction) quadruples (direction: an index of FACE_STEPS). */
  faces: Int32Array;
  /** start[k]: how many of the faces belong to cells below layer k (length nz + 1). */
  start: Int32Array;
  /** cells[k]: how many of the cells drawn lie below layer k (length nz + 1). */
  cells: Int32Array;
  /** Only the shell: the faces that touch an empty cell or the grid's border. */
  shellOnly: boolean;
}

/** How many bits of a 6-bit face mask are set. */
const FACES_IN = Uint8Array.from({ length: 64 }, (_, m) => [0, 1, 2, 3, 4, 5].filter((d) => m & (1 << d)).length);

/**
 * The squares of the grid's filled cells: all six of every cell, or, when there are more than
 * `allUpTo`, only the faces a viewer can see (those touching an empty cell or the border; an
 * inner cell has none, so a shell has about a quarter of its boxes' triangles).
 *
 * Both passes walk the cells in memory order and sort by layer by counting: a walk layer by layer
 * strides through the grid, and at 256³ that took seconds.
 */
export function voxelFaces(grid: VoxelGrid, allUpTo = ALL_CELLS_UP_TO): VoxelFaces {
  const [nx, ny, nz] = grid.shape;
  const shellOnly = grid.filled > allUpTo;
  // Bit 0: filled; bits 1–6: the cell's faces to draw, once found.
  const cells = unpack(grid);
  const sx = ny * nz;
  const faceCount = new Int32Array(nz + 1);
  const cellCount = new Int32Array(nz + 1);
  for (let i = 0, c = 0; i < nx; i++)
    for (let j = 0; j < ny; j++)
      for (let k = 0; k < nz; k++, c++) {
        if ((cells[c]! & 1) === 0) continue;
        let mask = 63;
        if (shellOnly) {
          mask = 0;
          if (i === nx - 1 || (cells[c + sx]! & 1) === 0) mask |= 1;
          if (i === 0 || (cells[c - sx]! & 1) === 0) mask |= 2;
          if (j === ny - 1 || (cells[c + nz]! & 1) === 0) mask |= 4;
          if (j === 0 || (cells[c - nz]! & 1) === 0) mask |= 8;
          if (k === nz - 1 || (cells[c + 1]! & 1) === 0) mask |= 16;
          if (k === 0 || (cells[c - 1]! & 1) === 0) mask |= 32;
          if (mask === 0) continue;
        }
        cells[c] = 1 | (mask << 1);
        faceCount[k + 1]! += FACES_IN[mask]!;
        cellCount[k + 1]!++;
      }
  for (let k = 0; k < nz; k++) {
    faceCount[k + 1]! += faceCount[k]!;
    cellCount[k + 1]! += cellCount[k]!;
  }
  const faces = new Int32Array(4 * faceCount[nz]!);
  const next = faceCount.slice(0, nz);
  for (let i = 0, c = 0; i < nx; i++)
    for (let j = 0; j < ny; j++)
      for (let k = 0; k < nz; k++, c++) {
        const mask = cells[c]! >> 1;
        if (mask === 0) continue;
        for (let d = 0; d < 6; d++) {
          if ((mask & (1 << d)) === 0) continue;
          const at = 4 * next[k]!++;
          faces[at] = i;
          faces[at + 1] = j;
          faces[at + 2] = k;
          faces[at + 3] = d;
        }
      }
  return { faces, start: faceCount, cells: cellCount, shellOnly };
}

/** One byte per cell (1: filled), C order. */
function unpack(grid: VoxelGrid): Uint8Array {
  const total = grid.shape[0] * grid.shape[1] * grid.shape[2];
  const cells = new Uint8Array(total);
  const whole = total >> 3;
  for (let byte = 0; byte < whole; byte++) {
    const b = grid.bits[byte]!;
    if (b === 0) continue;
    const at = byte << 3;
    for (let bit = 0; bit < 8; bit++) cells[at + bit] = (b >> (7 - bit)) & 1;
  }
  for (let bit = whole << 3; bit < total; bit++) cells[bit] = (grid.bits[bit >> 3]! >> (7 - (bit & 7))) & 1;
  return cells;
}

/**
 * What a cut below layer k uncovers: the +z faces of layer k − 1's cells under a filled cell
 * (the others are shell faces already), and how many of those cells have no shell face.
 */
export function cutFaces(grid: VoxelGrid, k: number): { faces: Int32Array; newCells: number } {
  const [nx, ny] = grid.shape;
  const out: number[] = [];
  let newCells = 0;
  for (let i = 0; i < nx; i++)
    for (let j = 0; j < ny; j++) {
      if (!voxelFilled(grid, i, j, k - 1) || !filledAt(grid, i, j, k)) continue;
      out.push(i, j, k - 1, 4);
      if (FACE_STEPS.every(([di, dj, dk]) => filledAt(grid, i + di, j + dj, k - 1 + dk))) newCells++;
    }
  return { faces: Int32Array.from(out), newCells };
}

/** Whether (i, j, k) is a filled cell of the grid (outside it: empty). */
function filledAt(grid: VoxelGrid, i: number, j: number, k: number): boolean {
  const [nx, ny, nz] = grid.shape;
  return i >= 0 && j >= 0 && k >= 0 && i < nx && j < ny && k < nz && voxelFilled(grid, i, j, k);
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

/** "The nearest point of the surface is 0.5 from P, on a face; P is inside: signed distance −0.5." */
export function closestText(answer: MeshClosestAnswer): string {
  const where =
    answer.region === "face"
      ? "inside a face"
      : answer.region.startsWith("e")
        ? `on an edge (${answer.region})`
        : `at a vertex (${answer.region})`;
  const side = answer.distance === 0 ? "P is on the surface" : answer.inside ? "P is inside" : "P is outside";
  return `Distance from P to the surface: ${displayNumber(answer.distance)} (nearest point ${where} of triangle ${answer.triangle}); ${side}: signed distance ${displayNumber(answer.signed_distance)}.`;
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
