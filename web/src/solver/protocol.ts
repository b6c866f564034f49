// Messages between the solver client (main thread) and the Pyodide worker.
// Scenes go in as plain arrays and answers come back as Python's JSON string,
// so no Python object ever crosses into JavaScript (nothing to release).
import type { Scene } from "../state/scene";

/** One file of the py/raytri package, as shipped in the build. */
export interface SolverSource {
  /** Path inside the package, e.g. "intersect.py". */
  name: string;
  url: string;
}

export type ToWorker =
  /** memoryHook: expose self.__raytriMemory for the benchmark (never set on a student's page). */
  | {
      type: "init";
      indexURL: string;
      sources: SolverSource[];
      memoryHook?: boolean;
      /** The page's private channel: every later request and answer goes through it. */
      port?: MessagePort;
    }
  | { type: "solve"; id: number; scene: Scene }
  /** Edited solver files ({"intersect.py": text, …}); tried on `scene` before they are kept. */
  | { type: "load"; id: number; files: Record<string, string>; scene: Scene }
  | FanRequest
  | SolidRequest
  | { type: "ping"; id: number };

/**
 * Solid mode (solver/solid-worker.ts, raytri.mesh_web). A mesh to load: a built-in by its
 * raytri.shapes name, the npm package bunny, or the user's STL file as transferred bytes.
 */
export type SolidRequest =
  | { type: "mesh-load"; id: number; builtin?: string; bunny?: boolean; stl?: ArrayBuffer }
  | { type: "mesh-crossings"; id: number; P: Scene["P"]; r: Scene["r"] }
  | { type: "mesh-voxelize"; id: number; n: number }
  | { type: "mesh-closest"; id: number; P: Scene["P"] }
  /** Stops the voxelization that runs (its answer then says it was cancelled). */
  | { type: "mesh-cancel"; id: number };

/**
 * "mesh-answer": load's summary JSON and, when it worked, mesh_bytes' frame; "mesh-crossings"
 * answers crossings' JSON; "mesh-voxels" voxelize's frame (transferred), made a slab at a time
 * with "mesh-voxel-progress" after each slab (not an answer: the request still runs).
 */
export type SolidAnswer =
  | { type: "mesh-answer"; id: number; json: string; buffer: ArrayBuffer | null; ms: number }
  | { type: "mesh-crossings-answer"; id: number; json: string; ms: number }
  | { type: "mesh-voxels"; id: number; buffer: ArrayBuffer; ms: number }
  | { type: "mesh-voxel-progress"; id: number; done: number; total: number }
  | { type: "mesh-closest-answer"; id: number; json: string; ms: number }
  | { type: "mesh-cancelled"; id: number };

/** A ray fan (mode=fan): N directions as 3N float64, transferred (not copied) to the worker. */
export interface FanRequest {
  type: "fan";
  id: number;
  scene: Scene;
  directions: Float64Array;
}

/** The fan's arrays as one buffer in raytri.fan.layout's order, transferred back. */
export interface FanAnswer {
  type: "fan-answer";
  id: number;
  /** null when Python refused the request (error says why). */
  buffer: ArrayBuffer | null;
  error?: string;
  count: number;
  ms: number;
}

export type FromWorker =
  | { type: "progress"; stage: string; progress: number }
  | { type: "ready"; versions: Record<string, string>; startMs: number; fromSnapshot: boolean }
  | { type: "answer"; id: number; json: string; ms: number }
  | { type: "failed"; message: string }
  /** The edited files are in use (ok), or were refused with Python's traceback (the last good kept). */
  | { type: "loaded"; id: number; ok: boolean; traceback: string }
  | FanAnswer
  | SolidAnswer
  | { type: "pong"; id: number };

/** The minimal Worker surface the client uses, so tests can pass a fake. */
export interface WorkerLike {
  postMessage(message: ToWorker, transfer?: Transferable[]): void;
  terminate(): void;
  onmessage: ((event: MessageEvent<FromWorker>) => void) | null;
  onerror: ((event: ErrorEvent | Event) => void) | null;
  onmessageerror: ((event: MessageEvent) => void) | null;
}
