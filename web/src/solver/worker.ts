/// <reference lib="webworker" />
// The Pyodide side: load the runtime and numpy from the app's own pyodide/ folder, write the
// py/raytri files into Python's file system, then answer solve requests with raytri.web.solve.
import { loadPyodide, type PyodideAPI } from "pyodide";
import type { FromWorker, SolverSource, ToWorker } from "./protocol";

declare const self: DedicatedWorkerGlobalScope;

const PACKAGE_DIR = "/home/pyodide/raytri";
let solve: ((sceneJson: string) => string) | null = null;

const post = (message: FromWorker) => self.postMessage(message);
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

async function start(indexURL: string, sources: SolverSource[]): Promise<void> {
  const t0 = performance.now();
  progress("Loading Python (Pyodide) and numpy…", 0.1);
  // The solver files download while the runtime and numpy do.
  const files = fetchSources(sources);
  let pyodide: PyodideAPI;
  try {
    pyodide = await loadPyodide({ indexURL, packages: ["numpy"] });
  } catch (err) {
    throw new Error(`Python (Pyodide) or numpy failed to load from ${indexURL}: ${String(err)}`);
  }
  progress("Loading the solver (py/raytri)…", 0.85);
  pyodide.FS.mkdirTree(PACKAGE_DIR);
  for (const [name, text] of await files) pyodide.FS.writeFile(`${PACKAGE_DIR}/${name}`, text);
  runtime = pyodide;
  goodFiles = Object.fromEntries(await files);
  // Kept for the worker's lifetime: the one long-lived proxy; every call passes strings only.
  solve = pyodide.runPython("import raytri.web\nraytri.web.solve") as (sceneJson: string) => string;
  const versions = JSON.parse(
    pyodide.runPython(
      "import json, sys, numpy, raytri; json.dumps({'python': sys.version.split()[0], " +
        "'numpy': numpy.__version__, 'raytri': raytri.__version__})",
    ) as string,
  ) as Record<string, string>;
  versions.pyodide = pyodide.version;
  post({ type: "ready", versions, startMs: performance.now() - t0 });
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
  solve = runtime.runPython("import raytri.web\nraytri.web.solve") as (sceneJson: string) => string;
  post({ type: "loaded", id: message.id, ok: traceback === "", traceback });
}

self.onmessage = (event: MessageEvent<ToWorker>) => {
  const message = event.data;
  if (message.type === "load") loadEdited(message);
  else if (message.type === "init") {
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
  }
};
