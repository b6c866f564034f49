// Simplifies a mesh for drawing, off the main thread (meshoptimizer's simplifier, WebAssembly).
// A rough copy first (simplifySloppy: a few hundred ms for a million faces), then one that keeps
// the shape (simplify: seconds). Each answer carries vertex normals for the copy's faces, so the
// main thread never loops over a big mesh.
import { MeshoptSimplifier } from "meshoptimizer/simplifier";
import { vertexNormals, type SimplifyAnswer, type SimplifyRequest } from "./simplify-math";

/** Largest error allowed, relative to the mesh's size: 1 % of it is under a pixel in most views. */
const ERROR = 0.01;

const scope = self as unknown as {
  onmessage: ((e: MessageEvent<SimplifyRequest>) => void) | null;
  postMessage(message: SimplifyAnswer, transfer: Transferable[]): void;
};

let latest = 0;

scope.onmessage = async ({ data }) => {
  latest = data.id;
  await MeshoptSimplifier.ready;
  const { id, positions, indices, targetFaces } = data;
  const send = (copy: Uint32Array, final: boolean) => {
    if (id !== latest) return;
    const normals = vertexNormals(positions, copy);
    scope.postMessage({ id, indices: copy, normals, final }, [copy.buffer, normals.buffer]);
  };
  const [rough] = MeshoptSimplifier.simplifySloppy(indices, positions, 3, null, 3 * targetFaces, ERROR);
  send(rough, false);
  // A newer mesh may have come meanwhile: yield once so its message is seen before the long part.
  await new Promise((resolve) => setTimeout(resolve, 0));
  if (id !== latest) return;
  const [kept] = MeshoptSimplifier.simplify(indices, positions, 3, 3 * targetFaces, ERROR);
  send(kept, true);
};
