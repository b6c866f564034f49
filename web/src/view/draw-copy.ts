// A mesh with more faces than this renderer draws at speed is drawn from a simplified copy made
// in a worker (./simplify-worker.ts); every crossing, voxel and distance still uses the whole mesh.
import type { SimplifyAnswer, SimplifyRequest } from "./simplify-math";

export interface DrawCopy {
  indices: Uint32Array;
  normals: Float32Array;
  final: boolean;
}

export class DrawCopier {
  private worker: Worker | null = null;
  private id = 0;
  private onCopy: ((copy: DrawCopy) => void) | null = null;
  private onFail: (() => void) | null = null;

  /**
   * Asks for a copy of about `targetFaces` faces: `onCopy` gets the rough one, then the final one;
   * `onFail` runs instead when the worker cannot run (then draw the whole mesh).
   */
  request(
    positions: Float32Array,
    indices: Uint32Array,
    targetFaces: number,
    onCopy: (copy: DrawCopy) => void,
    onFail: () => void,
  ): void {
    this.worker ??= this.start();
    this.onCopy = onCopy;
    this.onFail = onFail;
    const message: SimplifyRequest = { id: ++this.id, positions, indices, targetFaces };
    this.worker.postMessage(message);
  }

  /** Forgets the pending request: its answers are dropped. */
  cancel(): void {
    this.id++;
    this.onCopy = this.onFail = null;
  }

  dispose(): void {
    this.cancel();
    this.worker?.terminate();
    this.worker = null;
  }

  private start(): Worker {
    const worker = new Worker(new URL("./simplify-worker.ts", import.meta.url), {
      type: "module",
      name: "raytri-simplify",
    });
    worker.onmessage = ({ data }: MessageEvent<SimplifyAnswer>) => {
      if (data.id === this.id) this.onCopy?.(data);
    };
    worker.onerror = (event) => {
      event.preventDefault();
      const fail = this.onFail;
      this.dispose();
      fail?.();
    };
    return worker;
  }
}
