// The worker's side of solid mode: raytri.mesh_web keeps one mesh in Python, and these
// handlers pass it strings and bytes only (a Uint8Array in, a bytes proxy out, copied into an
// ArrayBuffer and destroyed at once, then transferred to the page).
import type { PyodideAPI } from "pyodide";
import { decodeFrame } from "../state/solid";
import type { FromWorker, SolidRequest, ToWorker } from "./protocol";

type Post = (message: FromWorker, transfer?: Transferable[]) => void;
type PyBytes = { toJs(): Uint8Array; destroy(): void };
type PyCallable = ((...args: unknown[]) => unknown) & { destroy(): void };

export const isSolidRequest = (message: ToWorker): message is SolidRequest => message.type.startsWith("mesh-");

/** Calls raytri.mesh_web.<name>(...args) and releases the function's proxy. */
function call<T>(py: PyodideAPI, name: string, ...args: unknown[]): T {
  const fn = py.runPython(`import raytri.mesh_web\nraytri.mesh_web.${name}`) as PyCallable;
  try {
    return fn(...args) as T;
  } finally {
    fn.destroy();
  }
}

/** A framed bytes answer as a transferable ArrayBuffer (the Python bytes released). */
function bytesOf(py: PyodideAPI, name: string, ...args: unknown[]): ArrayBuffer {
  const bytes = call<PyBytes>(py, name, ...args);
  try {
    return bytes.toJs().slice().buffer as ArrayBuffer;
  } finally {
    bytes.destroy();
  }
}

async function loadMesh(py: PyodideAPI, message: Extract<SolidRequest, { type: "mesh-load" }>): Promise<string> {
  if (message.stl) return call<string>(py, "load_stl", new Uint8Array(message.stl));
  if (message.bunny) {
    const { positions, cells } = await import("bunny");
    return call<string>(py, "load_json", JSON.stringify({ positions, cells }));
  }
  return call<string>(py, "load_builtin", message.builtin ?? "split-cube");
}

/** The voxelization that runs (one at a time): its request id, and whether it was stopped. */
let running: { id: number; stopped: boolean } | null = null;
/** Each slab of rows is sized to take about this long, so other requests wait no longer. */
const SLAB_MS = 25;
/** Lets the worker's queued messages (a drag's crossings, a cancel) run between slabs. */
const yieldToMessages = () => new Promise<void>((resolve) => setTimeout(resolve, 0));

function failedFrame(json: string): ArrayBuffer {
  const text = new TextEncoder().encode(json);
  const frame = new Uint8Array(4 + text.length);
  new DataView(frame.buffer).setUint32(0, text.length, true);
  frame.set(text, 4);
  return frame.buffer;
}

/**
 * Voxelizes at n³ a slab of x rows at a time (raytri.mesh_web.voxelize with "rows"), each slab
 * sized to take about SLAB_MS, reporting progress and stopping when cancelled or replaced.
 */
async function voxelize(py: PyodideAPI, id: number, n: number, post: Post): Promise<ArrayBuffer> {
  const job = { id, stopped: false };
  if (running) running.stopped = true;
  running = job;
  try {
    let rows = 1;
    for (let i0 = 0; ;) {
      const i1 = Math.min(n, i0 + rows);
      const t = performance.now();
      const frame = bytesOf(py, "voxelize", JSON.stringify({ shape: [n, n, n], rows: [i0, i1] }));
      if (i1 === n) return frame;
      if (decodeFrame(frame).header.ok !== true) return frame;
      post({ type: "mesh-voxel-progress", id, done: i1, total: n });
      const took = Math.max(performance.now() - t, 0.1);
      // At most twice as many rows as the last slab: the rows near the grid's edge are often empty.
      rows = Math.max(1, Math.min(2 * rows, Math.round((rows * SLAB_MS) / took)));
      i0 = i1;
      await yieldToMessages();
      if (job.stopped) return failedFrame(JSON.stringify({ ok: false, cancelled: true, error: "cancelled" }));
    }
  } finally {
    if (running === job) running = null;
  }
}

/** Answers one solid-mode request; `py` is null until Python is ready (then nothing is asked). */
export async function handleSolid(py: PyodideAPI | null, message: SolidRequest, post: Post): Promise<void> {
  const t = performance.now();
  const ms = () => performance.now() - t;
  const failed = (err: unknown) => JSON.stringify({ ok: false, error: `internal error (${String(err)})` });
  if (message.type === "mesh-cancel") {
    if (running) running.stopped = true;
    post({ type: "mesh-cancelled", id: message.id });
  } else if (message.type === "mesh-load") {
    if (running) running.stopped = true; // its grid would mix two meshes
    let json: string;
    let buffer: ArrayBuffer | null = null;
    try {
      if (!py) throw new Error("Python is not ready");
      json = await loadMesh(py, message);
      if ((JSON.parse(json) as { ok?: boolean }).ok === true) buffer = bytesOf(py, "mesh_bytes");
    } catch (err) {
      json = failed(err);
    }
    post({ type: "mesh-answer", id: message.id, json, buffer, ms: ms() }, buffer ? [buffer] : []);
  } else if (message.type === "mesh-crossings" || message.type === "mesh-closest") {
    let json: string;
    try {
      if (!py) throw new Error("Python is not ready");
      json =
        message.type === "mesh-crossings"
          ? call<string>(py, "crossings", JSON.stringify({ P: message.P, r: message.r }))
          : call<string>(py, "closest", JSON.stringify({ P: message.P }));
    } catch (err) {
      json = failed(err);
    }
    const type = message.type === "mesh-crossings" ? "mesh-crossings-answer" : "mesh-closest-answer";
    post({ type, id: message.id, json, ms: ms() });
  } else {
    let buffer: ArrayBuffer;
    try {
      if (!py) throw new Error("Python is not ready");
      buffer = await voxelize(py, message.id, message.n, post);
    } catch (err) {
      buffer = failedFrame(failed(err));
    }
    post({ type: "mesh-voxels", id: message.id, buffer, ms: ms() }, [buffer]);
  }
}
