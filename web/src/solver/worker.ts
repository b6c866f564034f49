/// <reference lib="webworker" />
// The Pyodide side: load the runtime and numpy from the app's own pyodide/ folder, write the
// py/raytri files into Python's file system, then answer solve requests with raytri.web.solve
// and ray fans (mode=fan) with raytri.fan.fan_bytes.
import { loadPyodide, type PyodideAPI } from "pyodide";
import type { FanRequest, FromWorker, SolverSource, ToWorker } from "./protocol";
import { startPython, type StartInfo } from "./snapshot-restore";
import { handleSolid, isSolidRequest } from "./solid-worker";

declare const self: DedicatedWorkerGlobalScope;

const PACKAGE_DIR = "/home/pyodide/raytri";
let solve: ((sceneJson: string) => string) | null = null;
/** raytri.fan.fan_bytes; it returns a PyProxy of bytes, destroyed after every call. */
let fanBytes: ((...args: unknown[]) => { toJs(): Uint8Array; destroy(): void }) | null = null;

/**
 * The page's private channel (a MessagePort from init), bound once before any solver code runs:
 * Python's `js` module is this worker's global scope, which holds neither the port nor this
 * binding, so an edited solver can neither forge an answer nor patch how answers are sent.
 */
let send: ((message: FromWorker, transfer: Transferable[]) => void) | null = null;
const post = (message: FromWorker, transfer: Transferable[] = []) =>
  send ? send(message, transfer) : self.postMessage(message, transfer);
const progress = (stage: string, fraction: number) => post({ type: "progress", stage, progress: fraction });

async function fetchSources(sources: SolverSource[]): Promise<[string, string][]> {
  return Promise.all(
    sources.map(async ({ name, url }) => {
      const response = await fetch(url);
      if (!response.ok) throw new Error(`could not fetch the solver file ${name} (HTTP ${response.status})`);
      return [name, await response.text()] as [string, string];
    }),
  );
}

/**
 * Rejects when the runtime cannot start. A missing or corrupt pyodide.asm.wasm makes Emscripten
 * only warn ("wasm instantiation failed!") and abort inside a promise loadPyodide never settles,
 * so the warning and any unhandled rejection during start-up are turned into an error here.
 */
let starting = true;
let failStart: ((err: Error) => void) | null = null;
const warn = console.warn.bind(console);
console.warn = (...args: unknown[]) => {
  warn(...args);
  const text = args.map(String).join(" ");
  if (starting && /instantiation failed|HTTP status code is not ok|Aborted/i.test(text)) failStart?.(new Error(text));
};
self.addEventListener("unhandledrejection", (event) => {
  if (!starting || !failStart) return;
  event.preventDefault();
  failStart(event.reason instanceof Error ? event.reason : new Error(String(event.reason)));
});

/** loadPyodide, failing instead of hanging (see above). */
function boot(options: Parameters<typeof loadPyodide>[0]): Promise<PyodideAPI> {
  const failure = new Promise<never>((_, reject) => (failStart = reject));
  return Promise.race([loadPyodide(options), failure]).finally(() => (failStart = null));
}

/** Start-up: the runtime, the snapshot, numpy and the solver files are all requested at once. */
async function start(indexURL: string, sources: SolverSource[]): Promise<void> {
  const t0 = performance.now();
  progress("Loading Python (Pyodide) and numpy…", 0.1);
  // The solver files download while the runtime does (Pyodide fetches numpy's wheel early itself).
  const files = fetchSources(sources);
  let pyodide: PyodideAPI;
  let start: StartInfo;
  try {
    // ---- start-up path (snapshot-restore.ts): numpy snapshot → plain snapshot → normal start ----
    ({ pyodide, start } = await startPython(indexURL, files, boot));
    if (memoryHook) Object.assign(self, { __raytriStart: start }); // read by npm run bench
    // ---- end of start-up path ----
  } catch (err) {
    throw new Error(`Python (Pyodide) or numpy failed to load from ${indexURL}: ${String(err)}`);
  }
  // A missing or corrupt wheel does not make loadPyodide fail; it only reports the error.
  if (!("numpy" in pyodide.loadedPackages)) {
    throw new Error(`numpy failed to load from ${indexURL}: the file is missing or corrupt`);
  }
  progress("Loading the solver (py/raytri)…", 0.85);
  pyodide.FS.mkdirTree(PACKAGE_DIR);
  for (const [name, text] of await files) pyodide.FS.writeFile(`${PACKAGE_DIR}/${name}`, text);
  runtime = pyodide;
  goodFiles = Object.fromEntries(await files);
  // Kept for the worker's lifetime: the long-lived proxies; solve passes strings only.
  solve = pyodide.runPython("import raytri.web\nraytri.web.solve") as (sceneJson: string) => string;
  fanBytes = pyodide.runPython("import raytri.fan\nraytri.fan.fan_bytes") as typeof fanBytes;
  const versions = JSON.parse(
    pyodide.runPython(
      "import json, sys, numpy, raytri; json.dumps({'python': sys.version.split()[0], " +
        "'numpy': numpy.__version__, 'raytri': raytri.__version__})",
    ) as string,
  ) as Record<string, string>;
  versions.pyodide = pyodide.version;
  versions.start = start.summary; // shown in the engine's tooltip
  if (memoryHook) exposeMemory(pyodide);
  starting = false;
  post({ type: "ready", versions, startMs: performance.now() - t0, fromSnapshot: start.path !== "normal start" });
}

// ---- Edited solver files (the Python tab) ----
let runtime: PyodideAPI | null = null;
/** The files of the solver in use: the shipped ones, or the last edit that passed its probe. */
let goodFiles: Record<string, string> = {};

/**
 * Forgets every raytri module, imports the package again, and runs the edited solver on the
 * current scene with tracebacks on: "" when it works, else the traceback.
 */
const PROBE = `
import importlib, json, shutil, sys, traceback
def _raytri_reload(scene_json):
    sys.dont_write_bytecode = True
    shutil.rmtree("${PACKAGE_DIR}/__pycache__", ignore_errors=True)
    for name in [m for m in sys.modules if m == "raytri" or m.startswith("raytri.")]:
        del sys.modules[name]
    importlib.invalidate_caches()
    try:
        import raytri.web
        from raytri.intersect import intersect
        from raytri.closest import closest_point
        s = json.loads(scene_json)
        intersect(s["P"], s["r"], s["v1"], s["v2"], s["v3"]).to_dict()
        closest_point(s["P"], s["v1"], s["v2"], s["v3"]).to_dict()
        json.loads(raytri.web.solve(scene_json))
        return ""
    except BaseException:
        return traceback.format_exc()
_raytri_reload
`;

function writeFiles(py: PyodideAPI, files: Record<string, string>): void {
  for (const [name, text] of Object.entries(files)) {
    if (!/^[a-z_][a-z0-9_]*\.py$/.test(name)) continue; // only files of the package itself
    py.FS.writeFile(`${PACKAGE_DIR}/${name}`, text);
  }
}

function reloadSolver(py: PyodideAPI, sceneJson: string): string {
  const probe = py.runPython(PROBE) as ((s: string) => string) & { destroy(): void };
  try {
    return probe(sceneJson);
  } finally {
    probe.destroy();
  }
}

function loadEdited(message: Extract<ToWorker, { type: "load" }>): void {
  if (!runtime) return;
  const sceneJson = JSON.stringify(message.scene);
  writeFiles(runtime, message.files);
  const traceback = reloadSolver(runtime, sceneJson);
  if (traceback) {
    writeFiles(runtime, goodFiles); // keep the last good solver running
    reloadSolver(runtime, sceneJson);
  } else goodFiles = { ...goodFiles, ...message.files };
  (solve as unknown as { destroy?: () => void } | null)?.destroy?.();
  (fanBytes as unknown as { destroy?: () => void } | null)?.destroy?.();
  solve = runtime.runPython("import raytri.web\nraytri.web.solve") as (sceneJson: string) => string;
  fanBytes = runtime.runPython("import raytri.fan\nraytri.fan.fan_bytes") as typeof fanBytes;
  post({ type: "loaded", id: message.id, ok: traceback === "", traceback });
}

/** Set by the benchmark's init message only: students' pages expose nothing. */
let memoryHook = false;

/**
 * Benchmark hook (npm run bench, `leak`): the wasm heap's size and Python's live object blocks,
 * read from outside with Playwright's worker.evaluate(). Reads only; holds no proxy.
 */
function exposeMemory(pyodide: PyodideAPI): void {
  const blocks = pyodide.runPython("import sys\nsys.getallocatedblocks") as (() => number) & { destroy(): void };
  Object.assign(self, {
    __raytriMemory: () => ({
      wasmBytes: (pyodide as unknown as { _module: { HEAPU8: Uint8Array } })._module.HEAPU8.byteLength,
      pythonBlocks: blocks(),
    }),
  });
}

/** One ray fan: directions in as bytes, every array back in one transferred buffer. */
function answerFan(message: FanRequest): void {
  const t = performance.now();
  const count = message.directions.length / 3;
  let bytes: { toJs(): Uint8Array; destroy(): void } | null = null;
  try {
    if (!fanBytes) throw new Error("the solver is not loaded");
    const directions = new Uint8Array(message.directions.buffer, message.directions.byteOffset, count * 24);
    bytes = fanBytes(JSON.stringify(message.scene), directions);
    const out = bytes.toJs(); // a copy in JS memory; the Python bytes go with destroy()
    post({ type: "fan-answer", id: message.id, buffer: out.buffer as ArrayBuffer, count, ms: performance.now() - t }, [
      out.buffer as ArrayBuffer,
    ]);
  } catch (err) {
    post({ type: "fan-answer", id: message.id, buffer: null, error: String(err), count, ms: performance.now() - t });
  } finally {
    bytes?.destroy();
  }
}

self.onmessage = (event: MessageEvent<ToWorker>) => {
  const message = event.data;
  if (message.type === "init" && message.port && !send) {
    const port = message.port;
    const bound = port.postMessage.bind(port) as (message: unknown, transfer: Transferable[]) => void;
    send = bound;
    port.onmessage = (e: MessageEvent<ToWorker>) => handle(e.data);
  } else if (send) return; // after init, only the private channel is heard
  handle(message);
};

function handle(message: ToWorker): void {
  if (message.type === "load") loadEdited(message);
  else if (message.type === "init") {
    memoryHook = message.memoryHook === true;
    start(message.indexURL, message.sources).catch((err: unknown) =>
      post({ type: "failed", message: err instanceof Error ? err.message : String(err) }),
    );
  } else if (message.type === "solve" && solve) {
    const t = performance.now();
    let json: string;
    try {
      json = solve(JSON.stringify(message.scene));
    } catch (err) {
      // raytri.web.solve never raises by contract; this guards against a broken solver file.
      json = JSON.stringify({ ok: false, error: `The solver raised an error: ${String(err)}` });
    }
    post({ type: "answer", id: message.id, json, ms: performance.now() - t });
  } else if (message.type === "fan") {
    answerFan(message);
    // ---- solid mode (solver/solid-worker.ts) ----
  } else if (isSolidRequest(message)) {
    void handleSolid(runtime, message, post);
    // ---- end of solid mode ----
  } else if (message.type === "ping") {
    post({ type: "pong", id: message.id });
  }
}
