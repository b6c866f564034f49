// The worker's side of solid mode: raytri.mesh_web keeps one mesh in Python, and these
// handlers pass it strings and bytes only (a Uint8Array in, a bytes proxy out, copied into an
// ArrayBuffer and destroyed at once, then transferred to the page).
import type { PyodideAPI } from "pyodide";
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

/** Answers one solid-mode request; `py` is null until Python is ready (then nothing is asked). */
export async function handleSolid(py: PyodideAPI | null, message: SolidRequest, post: Post): Promise<void> {
  const t = performance.now();
  const ms = () => performance.now() - t;
  const failed = (err: unknown) => JSON.stringify({ ok: false, error: `internal error (${String(err)})` });
  if (message.type === "mesh-load") {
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
  } else if (message.type === "mesh-crossings") {
    let json: string;
    try {
      if (!py) throw new Error("Python is not ready");
      json = call<string>(py, "crossings", JSON.stringify({ P: message.P, r: message.r }));
    } catch (err) {
      json = failed(err);
    }
    post({ type: "mesh-crossings-answer", id: message.id, json, ms: ms() });
  } else {
    let buffer: ArrayBuffer;
    try {
      if (!py) throw new Error("Python is not ready");
      const n = message.n;
      buffer = bytesOf(py, "voxelize", JSON.stringify({ shape: [n, n, n] }));
    } catch (err) {
      const text = new TextEncoder().encode(failed(err));
      const frame = new Uint8Array(4 + text.length);
      new DataView(frame.buffer).setUint32(0, text.length, true);
      frame.set(text, 4);
      buffer = frame.buffer;
    }
    post({ type: "mesh-voxels", id: message.id, buffer, ms: ms() }, [buffer]);
  }
}
