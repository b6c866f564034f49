// How the worker starts Python, fastest first; each refusal is logged once and named in the
// engine's tooltip:
//   1. the numpy snapshot (numpy-snapshot.bin, scripts/make-snapshot.mjs): numpy and raytri
//      already imported; numpy's side modules placed before Python starts (side-modules.mjs);
//   2. the plain snapshot (snapshot.bin): Python started, then numpy's wheel loaded as usual;
//   3. a normal start.
import type { loadPyodide, PyodideAPI } from "pyodide";
import { FORMAT, placeSideModules, solverHash, withPreRun } from "./side-modules.mjs";

export type StartPath = "numpy snapshot" | "plain snapshot" | "normal start";

export interface StartInfo {
  path: StartPath;
  /** loadPyodide of the path that answered, ms. */
  restoreMs: number;
  /** Why each faster path was refused. */
  refused: string[];
  /** One sentence for the engine's tooltip. */
  summary: string;
}

type Options = NonNullable<Parameters<typeof loadPyodide>[0]>;
export type Boot = (options: Options) => Promise<PyodideAPI>;

/** numpy-snapshot.json, written by scripts/make-snapshot.mjs. */
interface NumpySnapshotMeta {
  format: number;
  buildId: string;
  wheel: { file: string; sha256: string };
  solver: string;
  sitePackages: string;
  sideModules: { path: string; file: string; bytes: number; sha256: string }[];
  tableStart: number;
  layout: [string, number, number][];
  handles: [number, string][];
  lastUsedSlot: number;
  loadedPackages: Record<string, string>;
  snapshotBytes: number;
}

/** The few Emscripten internals a restore touches (Pyodide 314.0.4). */
interface EmscriptenModule {
  growMemory(bytes: number): unknown;
  wasmTable: WebAssembly.Table;
  LDSO: { loadedLibsByHandle: Record<number, unknown> };
  __hiwire_set(index: number, value: unknown): void;
}

type Lock = Exclude<Awaited<Options["lockFileContents"]>, string | undefined>;

async function fetchOk(url: string, init?: RequestInit): Promise<Response> {
  const response = await fetch(url, init);
  if (!response.ok) throw new Error(`${url.slice(url.lastIndexOf("/") + 1)}: HTTP ${response.status}`);
  return response;
}

/** compileStreaming (compiles while downloading), or from bytes when the server's type is not application/wasm. */
async function compileSideModule(url: string): Promise<WebAssembly.Module> {
  try {
    return await WebAssembly.compileStreaming(fetchOk(url));
  } catch {
    return WebAssembly.compile(await (await fetchOk(url)).arrayBuffer());
  }
}

/**
 * Python: numpy's files are not in the image. The first import of a numpy submodule the image
 * lacks unpacks that subpackage's files from the wheel (fetched once, kept in memory), then the
 * normal finders find it.
 */
const LAZY_FILES = `
import sys
class _NumpyFiles:
    def __init__(self, fetch, site):
        self.fetch, self.site, self.wheel, self.done = fetch, site, None, set()
    def find_spec(self, name, path=None, target=None):
        parts = name.split(".")
        if parts[0] != "numpy" or len(parts) < 2 or parts[1] in self.done:
            return None
        self.done.add(parts[1])
        import importlib, io, zipfile
        if self.wheel is None:
            self.wheel = zipfile.ZipFile(io.BytesIO(self.fetch().to_bytes()))
        top = "numpy/" + parts[1]
        # not the .so files: every one is loaded already
        wanted = [n for n in self.wheel.namelist() if n.startswith((top + "/", top + ".")) and not n.endswith(".so")]
        self.wheel.extractall(self.site, wanted)
        importlib.invalidate_caches()
        return None
sys.meta_path.insert(0, _NumpyFiles(_raytri_fetch_wheel, _raytri_site))
del _NumpyFiles, _raytri_fetch_wheel, _raytri_site
`;

/** The wheel, synchronously (only ever inside a Python import): workers may use a synchronous XHR. */
function fetchWheelSync(url: string): ArrayBuffer {
  const request = new XMLHttpRequest();
  request.open("GET", url, false);
  request.responseType = "arraybuffer";
  request.send();
  if (request.status !== 200) throw new Error(`numpy's wheel: HTTP ${request.status}`);
  return request.response as ArrayBuffer;
}

async function restoreNumpySnapshot(
  indexURL: string,
  files: Promise<[string, string][]>,
  lock: Promise<Lock>,
  boot: Boot,
): Promise<PyodideAPI> {
  // Everything at once: metadata, image, the runtime's module, the side modules.
  const abort = new AbortController();
  const image = fetchOk(`${indexURL}numpy-snapshot.bin`, { signal: abort.signal }).then((r) => r.arrayBuffer());
  image.catch(() => {});
  const create = import(/* @vite-ignore */ `${indexURL}pyodide.asm.mjs`).then(
    (m: { default: (settings: unknown) => unknown }) => m.default,
  );
  try {
    const meta = (await (await fetchOk(`${indexURL}numpy-snapshot.json`)).json()) as NumpySnapshotMeta;
    if (meta.format !== FORMAT) throw new Error(`its metadata has format ${meta.format}, not ${FORMAT}`);
    const sides = meta.sideModules.map((s) => compileSideModule(indexURL + s.file));
    sides.forEach((s) => s.catch(() => {}));
    if ((await solverHash(await files)) !== meta.solver)
      throw new Error("it holds other solver files than the build's");
    if ((await lock).packages["numpy"]?.sha256 !== meta.wheel.sha256)
      throw new Error("it was made with another numpy wheel");
    const modules = await Promise.all(sides);
    const sized = image.then((bytes) => {
      if (bytes.byteLength !== meta.snapshotBytes)
        throw new Error(`it is ${bytes.byteLength} bytes, not ${meta.snapshotBytes}`);
      return bytes;
    });
    const createModule = await create;
    let placedWrong: Error | null = null;
    const pyodide = await boot({
      indexURL,
      lockFileContents: lock,
      packageBaseUrl: indexURL,
      _loadSnapshot: sized,
      createPyodideModule: ((settings: { API: { config: { BUILD_ID: string } } }) => {
        if (settings.API.config.BUILD_ID !== meta.buildId) throw new Error("it was made by another runtime build");
        return withPreRun(createModule, (Module: EmscriptenModule) => {
          // 314.0.4 ignores INITIAL_MEMORY (pyodide#6254): the heap must hold the image before it is copied in.
          Module.growMemory(meta.snapshotBytes);
          const sideModules = meta.sideModules.map((s, i) => ({ path: s.path, module: modules[i]! }));
          const { layout, dsos } = placeSideModules(Module, sideModules, meta.tableStart);
          if (JSON.stringify(layout) !== JSON.stringify(meta.layout)) {
            placedWrong = new Error("numpy's side modules landed elsewhere than when it was made");
            throw placedWrong;
          }
          // dlopen's handles live in the restored memory: point them at the new instances.
          for (const [handle, name] of meta.handles) Module.LDSO.loadedLibsByHandle[handle] = dsos[name];
        })(settings);
      }) as Options["createPyodideModule"],
    } as unknown as Options).catch((err: unknown) => {
      throw placedWrong ?? err;
    });
    const Module = (pyodide as unknown as { _module: EmscriptenModule })._module;
    if (Module.wasmTable.length <= meta.lastUsedSlot)
      throw new Error(`the function table has ${Module.wasmTable.length} slots, the image uses ${meta.lastUsedSlot}`);
    // pyodide.loadedPackages is hiwire entry 6, emptied while the image was taken.
    Module.__hiwire_set(6, pyodide.loadedPackages);
    Object.assign(pyodide.loadedPackages, meta.loadedPackages);
    // The image froze the random generators' state: every start would draw the same numbers.
    pyodide.runPython("import random, numpy\nrandom.seed()\nnumpy.random.seed()");
    pyodide.globals.set("_raytri_fetch_wheel", () => fetchWheelSync(indexURL + meta.wheel.file));
    pyodide.globals.set("_raytri_site", meta.sitePackages);
    pyodide.runPython(LAZY_FILES);
    return pyodide;
  } catch (err) {
    abort.abort();
    throw err;
  }
}

const fetchImage = (url: string): Promise<ArrayBuffer> => fetchOk(url).then((r) => r.arrayBuffer());
const why = (err: unknown) => (err instanceof Error ? err.message : String(err)).split("\n")[0]!;

/** Python with numpy loaded and raytri imported or importable: the fastest path that works. */
export async function startPython(
  indexURL: string,
  files: Promise<[string, string][]>,
  boot: Boot,
): Promise<{ pyodide: PyodideAPI; start: StartInfo }> {
  const lock = fetchOk(`${indexURL}pyodide-lock.json`).then((r) => r.json() as Promise<Lock>);
  lock.catch(() => {});
  const refused: string[] = [];
  let t = performance.now();
  try {
    const pyodide = await restoreNumpySnapshot(indexURL, files, lock, boot);
    const summary = "started from a memory snapshot with numpy and raytri inside";
    return { pyodide, start: { path: "numpy snapshot", restoreMs: performance.now() - t, refused, summary } };
  } catch (err) {
    refused.push(`numpy snapshot: ${why(err)}`);
    console.warn(`raytri: the numpy snapshot did not restore (${why(err)}); starting from the plain snapshot`);
  }
  t = performance.now();
  const snapshot = fetchImage(`${indexURL}snapshot.bin`);
  snapshot.catch(() => {});
  try {
    const pyodide = await boot({
      indexURL,
      packages: ["numpy"],
      lockFileContents: lock,
      packageBaseUrl: indexURL,
      _loadSnapshot: snapshot,
    });
    const summary = `started from a memory snapshot, numpy loaded after it (${refused.join("; ")})`;
    return { pyodide, start: { path: "plain snapshot", restoreMs: performance.now() - t, refused, summary } };
  } catch (err) {
    refused.push(`plain snapshot: ${why(err)}`);
    console.warn(`raytri: the start-up snapshot did not restore (${why(err)}); starting Python from scratch`);
  }
  t = performance.now();
  const pyodide = await boot({ indexURL, packages: ["numpy"] });
  const summary = `started without a memory snapshot (${refused.join("; ")})`;
  return { pyodide, start: { path: "normal start", restoreMs: performance.now() - t, refused, summary } };
}
