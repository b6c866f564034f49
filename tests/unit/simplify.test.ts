import { IcosahedronGeometry } from "three";
import { mergeVertices } from "three/addons/utils/BufferGeometryUtils.js";
import { describe, expect, it } from "vitest";
import { drawFaceLimit, GPU_FACES, SOFTWARE_FACES, vertexNormals } from "../../web/src/view/simplify-math";

describe("the drawing copy of a big mesh", () => {
  it("draws far fewer faces on a software rasteriser than on a GPU", () => {
    expect(drawFaceLimit(true)).toBe(SOFTWARE_FACES);
    expect(drawFaceLimit(false)).toBe(GPU_FACES);
    expect(SOFTWARE_FACES).toBeLessThan(GPU_FACES);
  });

  it("makes the vertex normals three.js's computeVertexNormals makes", () => {
    const sphere = mergeVertices(new IcosahedronGeometry(1.5, 3).deleteAttribute("normal").deleteAttribute("uv"));
    const positions = sphere.getAttribute("position").array as Float32Array;
    const indices = new Uint32Array(sphere.getIndex()!.array);
    sphere.computeVertexNormals();
    const expected = sphere.getAttribute("normal").array as Float32Array;
    const got = vertexNormals(positions, indices);
    expect(got.length).toBe(expected.length);
    for (let i = 0; i < got.length; i++) expect(got[i]).toBeCloseTo(expected[i]!, 5);
    // outward on a sphere: the normal is the position's direction
    for (let v = 0; v < positions.length; v += 3) {
      const r = Math.hypot(positions[v]!, positions[v + 1]!, positions[v + 2]!);
      expect(got[v]).toBeCloseTo(positions[v]! / r, 1);
    }
  });

  it("leaves a vertex no face uses at zero, and a degenerate face adds nothing", () => {
    const positions = new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0, 5, 5, 5, 2, 0, 0]);
    const normals = vertexNormals(positions, new Uint32Array([0, 1, 2, 0, 1, 4]));
    expect([...normals.subarray(0, 3)]).toEqual([0, 0, 1]);
    expect([...normals.subarray(9, 12)]).toEqual([0, 0, 0]);
    // (0,1,4) is collinear: vertex 4 has no normal
    expect([...normals.subarray(12, 15)]).toEqual([0, 0, 0]);
  });
});
