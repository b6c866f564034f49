// Asks ./voxel-worker.ts for a grid's squares; the newest request wins. Where a worker cannot
// start or fails, the squares are built on the main thread instead: slower, never missing.
import type { VoxelGrid } from "../state/solid";
import { buildVoxels, type VoxelBuilt } from "./voxel-build";

export class VoxelBuilder {
  private worker: Worker | null = null;
  private broken = typeof Worker === "undefined";
  private id = 0;
  private pending: { grid: VoxelGrid; allUpTo: number; fill: number; done: (built: VoxelBuilt) => void } | null = null;

  /** Builds `grid`'s squares and calls `done` with them (at once where no worker runs). */
  request(grid: VoxelGrid, allUpTo: number, fill: number, done: (built: VoxelBuilt) => void): void {
    const id = ++this.id;
    this.pending = { grid, allUpTo, fill, done };
    if (this.broken) return this.buildHere();
    try {
      this.worker ??= this.start();
      // A copy of the bits: the store keeps the grid.
      this.worker.postMessage({ id, grid: { ...grid, bits: grid.bits.slice() }, allUpTo, fill });
    } catch {
      this.fail();
    }
  }

  /** Forgets the pending request: its answer is dropped. */
  cancel(): void {
    this.id++;
    this.pending = null;
  }

  dispose(): void {
    this.cancel();
    this.worker?.terminate();
    this.worker = null;
  }

  private start(): Worker {
    const worker = new Worker(new URL("./voxel-worker.ts", import.meta.url), { type: "module", name: "raytri-voxels" });
    worker.onmessage = ({ data }: MessageEvent<VoxelBuilt>) => {
      if (data.id !== this.id || !this.pending) return;
      const { done } = this.pending;
      this.pending = null;
      done(data);
    };
    worker.onerror = (event) => {
      event.preventDefault();
      this.fail();
    };
    return worker;
  }

  private fail(): void {
    this.worker?.terminate();
    this.worker = null;
    this.broken = true;
    this.buildHere();
  }

  private buildHere(): void {
    if (!this.pending) return;
    const { grid, allUpTo, fill, done } = this.pending;
    this.pending = null;
    done(buildVoxels({ id: this.id, grid, allUpTo, fill }));
  }
}
