// What the drawing copy of a big mesh is: how many faces this renderer draws at speed, the
// messages to and from the simplifier's worker, and the copy's vertex normals.

/** Faces a GPU draws at speed; a software rasteriser (every pixel on the CPU) far fewer. */
export const GPU_FACES = 2_000_000;
export const SOFTWARE_FACES = 50_000;

/** The most faces to draw of a mesh on this renderer (more are drawn from a simplified copy). */
export const drawFaceLimit = (software: boolean): number => (software ? SOFTWARE_FACES : GPU_FACES);

export interface SimplifyRequest {
  id: number;
  positions: Float32Array;
  indices: Uint32Array;
  targetFaces: number;
}

export interface SimplifyAnswer {
  id: number;
  /** The copy's triangles, indices into the request's positions. */
  indices: Uint32Array;
  /** One normal per position, the normalised sum of its faces' area-weighted normals. */
  normals: Float32Array;
  /** false for the rough first copy, true for the one that keeps the shape. */
  final: boolean;
}

/**
 * Area-weighted vertex normals, as three.js's computeVertexNormals makes them.
 *
 * Parameters
 * ----------
 * positions : xyz of each vertex
 * indices : three vertex indices per triangle
 *
 * Returns
 * -------
 * Float32Array of unit normals, one per vertex (zero for a vertex no triangle uses).
 */
export function vertexNormals(positions: Float32Array, indices: Uint32Array): Float32Array {
  const sum = new Float64Array(positions.length);
  for (let t = 0; t < indices.length; t += 3) {
    const a = 3 * indices[t]!;
    const b = 3 * indices[t + 1]!;
    const c = 3 * indices[t + 2]!;
    const ux = positions[b]! - positions[a]!;
    const uy = positions[b + 1]! - positions[a + 1]!;
    const uz = positions[b + 2]! - positions[a + 2]!;
    const wx = positions[c]! - positions[a]!;
    const wy = positions[c + 1]! - positions[a + 1]!;
    const wz = positions[c + 2]! - positions[a + 2]!;
    // (b − a) × (c − a): twice the area, along the face's normal
    const nx = uy * wz - uz * wy;
    const ny = uz * wx - ux * wz;
    const nz = ux * wy - uy * wx;
    for (const v of [a, b, c]) {
      sum[v] = sum[v]! + nx;
      sum[v + 1] = sum[v + 1]! + ny;
      sum[v + 2] = sum[v + 2]! + nz;
    }
  }
  const normals = new Float32Array(positions.length);
  for (let v = 0; v < sum.length; v += 3) {
    const length = Math.hypot(sum[v]!, sum[v + 1]!, sum[v + 2]!);
    if (length === 0) continue;
    normals[v] = sum[v]! / length;
    normals[v + 1] = sum[v + 1]! / length;
    normals[v + 2] = sum[v + 2]! / length;
  }
  return normals;
}
