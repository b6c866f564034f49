// A closed UV sphere of radius 1 as a binary STL: 2·segments·(rings − 1) triangles, outward.
// The benchmark opens a million of them; the page tests a mesh bigger than a software renderer draws.
export function sphereStl(rings, segments) {
  const count = 2 * segments * (rings - 1);
  const out = Buffer.alloc(84 + 50 * count);
  out.writeUInt32LE(count, 80);
  const at = (i, j) => {
    const t = (Math.PI * i) / rings;
    const p = (2 * Math.PI * (j % segments)) / segments;
    return [Math.sin(t) * Math.cos(p), Math.sin(t) * Math.sin(p), Math.cos(t)];
  };
  let o = 84;
  const facet = (a, b, c) => {
    o += 12; // normal 0 0 0
    for (const v of [a, b, c]) for (const x of v) (out.writeFloatLE(x, o), (o += 4));
    o += 2;
  };
  for (let j = 0; j < segments; j++) facet(at(0, 0), at(1, j), at(1, j + 1));
  for (let i = 1; i < rings - 1; i++)
    for (let j = 0; j < segments; j++) {
      facet(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      facet(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  for (let j = 0; j < segments; j++) facet(at(rings - 1, j), at(rings, 0), at(rings - 1, j + 1));
  return out.subarray(0, o);
}
