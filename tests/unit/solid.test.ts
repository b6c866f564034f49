// Solid mode's pure parts: the framed answers of raytri.mesh_web (voxels, mesh), the parity text,
// and the mesh setting's action.
import { describe, expect, it } from "vitest";
import { createApp } from "../../web/src/state/actions";
import { DEFAULT_SCENE } from "../../web/src/state/scene";
import { DEFAULT_SETTINGS } from "../../web/src/state/settings";
import {
  decodeFrame,
  decodeMesh,
  decodeVoxels,
  closestText,
  cutFaces,
  parityText,
  voxelFaces,
  voxelFilled,
  type CrossingsAnswer,
  type VoxelGrid,
} from "../../web/src/state/solid";

/** An n³ grid with every cell filled, packed as numpy.packbits does. */
function fullGrid(n: number): VoxelGrid {
  const bits = new Uint8Array(Math.ceil((n * n * n) / 8)).fill(0xff);
  return {
    shape: [n, n, n],
    bounds: [
      [0, 0, 0],
      [1, 1, 1],
    ],
    filled: n * n * n,
    seconds: 0,
    bits,
  };
}

/** The cells (i, j, k) the squares belong to, each once, in the squares' order. */
function cellsOf(faces: Int32Array): number[][] {
  const out: number[][] = [];
  for (let n = 0; n < faces.length; n += 4) {
    const cell = [faces[n]!, faces[n + 1]!, faces[n + 2]!];
    if (out.at(-1)?.join() !== cell.join()) out.push(cell);
  }
  return out;
}

describe("voxel squares", () => {
  it("up to the limit, every cell is a box of six squares, by layer", () => {
    const drawn = voxelFaces(fullGrid(4));
    expect(drawn.shellOnly).toBe(false);
    expect(drawn.faces.length / 4).toBe(6 * 64);
    expect([...drawn.start]).toEqual([0, 96, 192, 288, 384]);
    expect([...drawn.cells]).toEqual([0, 16, 32, 48, 64]);
    const ks = cellsOf(drawn.faces).map((cell) => cell[2]!);
    expect(ks.every((k, n) => n === 0 || k >= ks[n - 1]!)).toBe(true);
    expect(new Set(cellsOf(drawn.faces).map((cell) => cell.join())).size).toBe(64);
  });

  it("above the limit only the shell: the cells with a face to show", () => {
    const drawn = voxelFaces(fullGrid(4), 10);
    expect(drawn.shellOnly).toBe(true);
    // 64 cells less the 2×2×2 inside.
    expect([...drawn.cells]).toEqual([0, 16, 28, 40, 56]);
  });
});

/** A grid of the given shape filled where `inside(i, j, k)`. */
function gridOf(shape: [number, number, number], inside: (i: number, j: number, k: number) => boolean): VoxelGrid {
  const [nx, ny, nz] = shape;
  const bits = new Uint8Array(Math.ceil((nx * ny * nz) / 8));
  let filled = 0;
  for (let i = 0; i < nx; i++)
    for (let j = 0; j < ny; j++)
      for (let k = 0; k < nz; k++) {
        if (!inside(i, j, k)) continue;
        const bit = (i * ny + j) * nz + k;
        bits[bit >> 3]! |= 0x80 >> (bit & 7);
        filled++;
      }
  return {
    shape,
    bounds: [
      [0, 0, 0],
      [1, 1, 1],
    ],
    filled,
    seconds: 0,
    bits,
  };
}

describe("a shell drawn face by face", () => {
  it("a full n³ grid shows its 6 n² outer faces, by layer", () => {
    const { faces, start } = voxelFaces(fullGrid(4), 0);
    expect(faces.length / 4).toBe(6 * 16);
    // Layer 0: 16 bottom faces and 4 × 4 side faces; the middle layers 16 sides each; the top 16 + 16.
    expect([...start]).toEqual([0, 32, 48, 64, 96]);
    const counts = [0, 0, 0, 0, 0, 0];
    for (let n = 3; n < faces.length; n += 4) counts[faces[n]!]!++;
    expect(counts).toEqual([16, 16, 16, 16, 16, 16]);
  });

  it("a lone cell has six faces; two touching cells hide the two between them", () => {
    expect(
      voxelFaces(
        gridOf([3, 3, 3], (i, j, k) => i === 1 && j === 1 && k === 1),
        0,
      ).faces.length / 4,
    ).toBe(6);
    const pair = voxelFaces(
      gridOf([3, 1, 1], (i) => i < 2),
      0,
    );
    expect(pair.faces.length / 4).toBe(10);
    // Cell 0 has no +x face (cell 1 is there), cell 1 no −x face.
    const of = (i: number) => [...pair.faces].filter((_, n) => n % 4 === 3 && pair.faces[n - 3] === i);
    expect(of(0)).not.toContain(0);
    expect(of(1)).not.toContain(1);
  });

  it("a cut uncovers the tops of the cells under filled ones, and counts the inner ones", () => {
    const grid = fullGrid(4);
    const cut = cutFaces(grid, 2);
    expect(cut.faces.length / 4).toBe(16);
    expect([...cut.faces].filter((_, n) => n % 4 === 2).every((k) => k === 1)).toBe(true);
    expect([...cut.faces].filter((_, n) => n % 4 === 3).every((d) => d === 4)).toBe(true);
    // Of layer 1's 16 cells, the 2×2 in the middle are inner (no shell face).
    expect(cut.newCells).toBe(4);
    expect(cutFaces(grid, 4).faces.length).toBe(0);
  });
});

describe("the voxel actions", () => {
  const grid = fullGrid(4);
  it("slice: a whole layer number up to nz, only once there is a grid", () => {
    const { store, actions } = createApp({ scene: DEFAULT_SCENE, settings: DEFAULT_SETTINGS, problems: [] });
    expect(actions.setVoxelSlice(2).ok).toBe(false);
    actions.voxelizing(4);
    actions.voxelProgress(1, 4);
    expect(store.solid.value.voxelDone).toBe(0.25);
    actions.receiveVoxels(grid);
    expect(store.solid.value.voxelizing).toBeNull();
    expect(actions.setVoxelSlice(2)).toEqual({ ok: true });
    expect(store.solid.value.voxelSlice).toBe(2);
    for (const bad of [-1, 5, 1.5, Number.NaN, "2"]) expect(actions.setVoxelSlice(bad).ok).toBe(false);
    expect(store.solid.value.voxelSlice).toBe(2);
    actions.setVoxelSlice(4);
    expect(store.solid.value.voxelSlice).toBeNull();
  });

  it("a cancelled voxelization keeps the grid before it", () => {
    const { store, actions } = createApp({ scene: DEFAULT_SCENE, settings: DEFAULT_SETTINGS, problems: [] });
    actions.receiveVoxels(grid);
    actions.voxelizing(64);
    actions.voxelsCancelled();
    expect(store.solid.value).toMatchObject({ voxels: grid, voxelizing: null, voxelCancelled: true });
    actions.voxelProgress(3, 4); // a late note of the cancelled run
    expect(store.solid.value.voxelDone).toBe(0);
  });
});

describe("the distance to the solid", () => {
  it("says where the nearest point is and signs the distance", () => {
    const base = {
      P: [1, 1, 1.5] as [number, number, number],
      triangle: 7,
      point: [1, 1, 2] as [number, number, number],
    };
    expect(closestText({ ...base, distance: 0.5, signed_distance: -0.5, inside: true, region: "face" })).toBe(
      "Distance from P to the surface: 0.5 (nearest point inside a face of triangle 7); P is inside: signed distance −0.5.",
    );
    expect(closestText({ ...base, distance: 2, signed_distance: 2, inside: false, region: "v3" })).toContain(
      "at a vertex (v3) of triangle 7); P is outside: signed distance 2.",
    );
  });
});

/** A frame as mesh_web._frame writes it: uint32 LE header length, JSON header, payload. */
function frame(header: unknown, payload: Uint8Array = new Uint8Array()): ArrayBuffer {
  const text = new TextEncoder().encode(JSON.stringify(header));
  const out = new Uint8Array(4 + text.length + payload.length);
  new DataView(out.buffer).setUint32(0, text.length, true);
  out.set(text, 4);
  out.set(payload, 4 + text.length);
  return out.buffer;
}

describe("voxel frames", () => {
  // A 2×2×3 grid (12 cells, 2 bytes) with cells (0,0,0), (0,1,2) and (1,1,1) filled:
  // bits 0, (0·2+1)·3+2 = 5 and (1·2+1)·3+1 = 10, most significant bit first (numpy.packbits).
  const bits = new Uint8Array([0b1000_0100, 0b0010_0000]);
  const header = {
    ok: true,
    shape: [2, 2, 3],
    bounds: [
      [0, 0, 0],
      [1, 1, 1],
    ],
    filled: 3,
    seconds: 0.012,
    bytes: 2,
  };

  it("decodes numpy.packbits in C order", () => {
    const grid = decodeVoxels(frame(header, bits));
    expect(grid.shape).toEqual([2, 2, 3]);
    expect(grid.filled).toBe(3);
    expect(grid.seconds).toBe(0.012);
    // By z layer: k = 0, 1, 2.
    expect(cellsOf(voxelFaces(grid).faces)).toEqual([
      [0, 0, 0],
      [1, 1, 1],
      [0, 1, 2],
    ]);
    expect([...voxelFaces(grid).cells]).toEqual([0, 1, 2, 3]);
    expect(voxelFilled(grid, 0, 1, 2)).toBe(true);
    expect(voxelFilled(grid, 1, 1, 2)).toBe(false);
  });

  it("throws Python's message on failure, and on a damaged frame", () => {
    expect(() => decodeVoxels(frame({ ok: false, error: "shape must be 3 integers" }))).toThrow(
      "shape must be 3 integers",
    );
    expect(() => decodeVoxels(frame(header, bits.slice(0, 1)))).toThrow("wrong size");
    expect(() => decodeFrame(new Uint8Array([1, 0]).buffer)).toThrow("shorter");
    expect(() => decodeFrame(new Uint8Array([200, 0, 0, 0, 123]).buffer)).toThrow("past its end");
  });

  it("decodes a mesh frame: float32 positions, then uint32 indices (at an unaligned offset)", () => {
    const positions = new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]);
    const indices = new Uint32Array([0, 1, 2]);
    const payload = new Uint8Array(48);
    payload.set(new Uint8Array(positions.buffer), 0);
    payload.set(new Uint8Array(indices.buffer), 36);
    const mesh = decodeMesh(frame({ ok: true, vertices: 3, faces: 1 }, payload));
    expect(Array.from(mesh.positions)).toEqual(Array.from(positions));
    expect(Array.from(mesh.indices)).toEqual([0, 1, 2]);
  });
});

describe("parity text", () => {
  const answer = (count: number, naive: number, inside: boolean): CrossingsAnswer => ({
    P: [0, 0, 0],
    r: [0, 0, 1],
    count,
    naive_count: naive,
    inside,
    on_surface: false,
    crossings: [],
    seconds: 0,
  });
  it("says inside for odd and outside for even, and what the naive count would say", () => {
    expect(parityText(answer(3, 3, true), false)).toBe("P is inside: 3 crossings ahead (odd)");
    expect(parityText(answer(1, 2, true), false)).toBe("P is inside: 1 crossing ahead (odd)");
    expect(parityText(answer(1, 2, true), true)).toBe("P is outside: 2 crossings ahead (even)");
    expect(parityText(answer(0, 0, false), false)).toBe("P is outside: 0 crossings ahead (even)");
  });
});

describe("the mesh action", () => {
  it("sets mesh= and refuses unknown names with a notice", () => {
    const { store, actions } = createApp({ scene: DEFAULT_SCENE, settings: DEFAULT_SETTINGS, problems: [] });
    expect(actions.setMesh("bunny")).toEqual({ ok: true });
    expect(store.settings.value.mesh).toBe("bunny");
    expect(actions.setMesh("teapot").ok).toBe(false);
    expect(store.settings.value.mesh).toBe("bunny");
    expect(store.notices.value.at(-1)).toContain("The mesh must be one of");
  });

  it("a user's file sets mesh=file and clears the old crossings and voxels", () => {
    const { store, actions } = createApp({ scene: DEFAULT_SCENE, settings: DEFAULT_SETTINGS, problems: [] });
    actions.receiveCrossings({} as CrossingsAnswer);
    actions.receiveMesh({
      name: "file",
      file: "part.stl",
      positions: new Float32Array(9),
      indices: new Uint32Array([0, 1, 2]),
      closed: false,
      bounds: [
        [0, 0, 0],
        [1, 1, 1],
      ],
    });
    expect(store.settings.value.mesh).toBe("file");
    expect(store.solid.value.crossings).toBeNull();
    actions.meshFailed("bad file");
    expect(store.solid.value.mesh?.file).toBe("part.stl");
    expect(store.solid.value.error).toBe("bad file");
  });
});
