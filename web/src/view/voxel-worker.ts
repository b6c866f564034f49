// Builds the voxel grid's squares off the main thread: at 256³, finding the shell and writing its
// quarter of a million squares took the main thread 0.6 s.
import { buildVoxels, builtBuffers, type VoxelBuildRequest, type VoxelBuilt } from "./voxel-build";

const scope = self as unknown as {
  onmessage: ((e: MessageEvent<VoxelBuildRequest>) => void) | null;
  postMessage(message: VoxelBuilt, transfer: Transferable[]): void;
};

scope.onmessage = ({ data }) => {
  const built = buildVoxels(data);
  scope.postMessage(built, builtBuffers(built));
};
