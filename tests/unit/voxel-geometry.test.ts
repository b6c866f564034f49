// The voxel squares as one geometry: where each corner lies, and which side faces out.
import { describe, expect, it } from "vitest";
import { Vector3 } from "three";
import { voxelFaces, type VoxelGrid } from "../../web/src/state/solid";
import { VoxelBuilder } from "../../web/src/view/voxel-builder";
import { squareArrays, squareGeometry } from "../../web/src/view/voxel-geometry";

const grid: VoxelGrid = {
  shape: [2, 1, 1],
  bounds: [
    [10, 20, 30],
    [14, 21, 33],
  ],
  filled: 1,
  seconds: 0,
  bits: Uint8Array.of(0b1000_0000),
};

describe("voxel squares as one geometry", () => {
  const faces = voxelFaces(grid).faces;
  const geometry = squareGeometry(grid, squareArrays(grid, faces, 0.9));
  const position = geometry.getAttribute("position");
  const normal = geometry.getAttribute("normal");
  const index = geometry.getIndex()!;
  // Cell (0, 0, 0) is 2 × 1 × 3; its centre, relative to the grid's low corner, is (1, 0.5, 1.5).
  const centre = new Vector3(1, 0.5, 1.5);

  it("a box is six squares of two triangles, 0.9 of the cell, around its centre", () => {
    expect(faces.length / 4).toBe(6);
    expect(index.count).toBe(36);
    const corner = new Vector3();
    for (let v = 0; v < position.count; v++) {
      corner.fromBufferAttribute(position, v).sub(centre);
      expect([Math.abs(corner.x), Math.abs(corner.y), Math.abs(corner.z)].map((x) => +x.toFixed(6))).toEqual([
        0.9, 0.45, 1.35,
      ]);
    }
  });

  it("each triangle turns counter-clockwise seen from outside, its normal outward", () => {
    const [a, b, c, n] = [new Vector3(), new Vector3(), new Vector3(), new Vector3()];
    for (let t = 0; t < index.count; t += 3) {
      const [i, j, k] = [index.getX(t), index.getX(t + 1), index.getX(t + 2)];
      a.fromBufferAttribute(position, i);
      b.fromBufferAttribute(position, j);
      c.fromBufferAttribute(position, k);
      const winding = b.clone().sub(a).cross(c.clone().sub(a)).normalize();
      n.fromBufferAttribute(normal, i);
      expect(winding.dot(n)).toBeCloseTo(1, 6);
      // Outward: from the cell's centre towards the triangle.
      expect(a.add(b).add(c).divideScalar(3).sub(centre).dot(n)).toBeGreaterThan(0);
    }
  });

  it("is bounded by the grid's box, relative to its low corner", () => {
    expect(geometry.boundingBox!.max.toArray()).toEqual([4, 1, 3]);
    expect(geometry.boundingBox!.min.toArray()).toEqual([0, 0, 0]);
  });
});

describe("the voxel builder", () => {
  it("builds on the main thread where no worker can run, with the counts by layer", () => {
    expect(typeof Worker).toBe("undefined");
    let built: Parameters<Parameters<VoxelBuilder["request"]>[3]>[0] | null = null;
    new VoxelBuilder().request(grid, 10, 0.9, (b) => (built = b));
    expect(built).not.toBeNull();
    expect([...built!.counts.start]).toEqual([0, 6]);
    expect([...built!.counts.cells]).toEqual([0, 1]);
    expect(built!.arrays.index.length).toBe(36);
  });
});
