#!/usr/bin/env node
// Writes Python's start-up memory snapshots into public/pyodide/ from the installed runtime:
//
// - numpy-snapshot.bin (+ .json metadata, + numpy-so/*.wasm): Pyodide's memory with numpy (linalg,
//   fft, random) and py/raytri already imported. numpy's 13 compiled extensions are wasm side
//   modules, not part of the memory, so they are instantiated in a fixed order at a fixed table
//   start in a preRun hook (web/src/solver/side-modules.mjs), here and again in the worker; the
//   metadata records where they landed, and the worker refuses the snapshot on any difference.
// - snapshot.bin: the plain one, Python started with the standard-library modules that loading
//   numpy, numpy and raytri import; the worker's fallback (numpy then loaded as usual).
//
// The worker falls back (numpy snapshot → plain snapshot → normal start) whenever a file is
// missing or does not match the runtime build, the numpy wheel or the solver files it is served
// with. Making them never fails an install: a failure is reported and the page falls back.
// Run by setup-pyodide.mjs (npm install) and before every build (`--if-stale`: only the numpy
// snapshot, only when the solver's files, the runtime or the wheel changed since it was made).
//   node scripts/make-snapshot.mjs [--if-stale]
import { createHash } from "node:crypto";
import { mkdir, readFile, readdir, rename, rm, writeFile } from "node:fs/promises";
import path from "node:path";
import { fileURLToPath, pathToFileURL } from "node:url";
import { unzipSync } from "fflate";
import { FORMAT, pickTableStart, placeSideModules, solverHash, withPreRun } from "../web/src/solver/side-modules.mjs";

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "..");
const dir = path.join(root, "public", "pyodide");
const SOLVER_DIR = path.join(root, "py", "raytri");
const SO_DIR = "numpy-so";

/** Imported before the snapshot is taken (found by diffing sys.modules around each step). */
const PRELOAD = [
  // by pyodide.loadPackage("numpy")
  "encodings.cp437",
  "tarfile",
  "email",
  "importlib.metadata",
  "zipfile",
  "shutil",
  "pathlib",
  // by import numpy
  "datetime",
  "numbers",
  "pickle",
  "sysconfig",
  "ctypes",
  "platform",
  // by raytri
  "dataclasses",
  "json",
  "math",
];
/** Also in the numpy snapshot: numpy's submodules raytri and the worker use, the worker's reload probe. */
const NUMPY_IMPORTS = ["numpy", "numpy.linalg", "numpy.fft", "numpy.random", "importlib", "traceback"];

const sha256 = (buf) => createHash("sha256").update(buf).digest("hex");

async function writeAtomic(file, data) {
  await writeFile(`${file}.part`, data);
  await rename(`${file}.part`, file);
}

const loader = () => import(pathToFileURL(path.join(dir, "pyodide.mjs")).href);

export async function makeSnapshot() {
  const { loadPyodide } = await loader();
  const pyodide = await loadPyodide({ indexURL: `${dir}/`, _makeSnapshot: true });
  pyodide.runPython(`import ${PRELOAD.join(", ")}`);
  const image = pyodide.makeMemorySnapshot();
  const file = path.join(dir, "snapshot.bin");
  await writeAtomic(file, image);
  return { file, bytes: image.length };
}

/** The solver's files as the build ships them (Vite copies py/raytri/*.py unchanged). */
async function solverFiles() {
  const names = (await readdir(SOLVER_DIR)).filter((n) => n.endsWith(".py")).sort();
  return Promise.all(names.map(async (n) => [n, await readFile(path.join(SOLVER_DIR, n), "utf8")]));
}

/** What the numpy snapshot depends on: the runtime build, the wheel, the solver's files. */
async function inputs() {
  const lock = JSON.parse(await readFile(path.join(dir, "pyodide-lock.json"), "utf8"));
  const entry = lock.packages.numpy;
  const wheel = await readFile(path.join(dir, entry.file_name));
  const { version } = JSON.parse(await readFile(path.join(root, "node_modules", "pyodide", "package.json"), "utf8"));
  const asm = await readFile(path.join(dir, "pyodide.mjs"), "utf8");
  const buildId = /BUILD_ID:"([0-9a-f]+)"/.exec(asm)?.[1];
  if (!buildId) throw new Error("no BUILD_ID in pyodide.mjs");
  const files = await solverFiles();
  return { entry, wheel, wheelSha256: sha256(wheel), version, buildId, files, solver: await solverHash(files) };
}

export async function makeNumpySnapshot(given) {
  const { entry, wheel, wheelSha256, version, buildId, files, solver } = given ?? (await inputs());
  if (wheelSha256 !== entry.sha256) throw new Error(`${entry.file_name} does not match pyodide-lock.json`);
  // The wheel's side modules, in a fixed (sorted) order, as separate files the browser compiles
  // while the snapshot downloads.
  const zip = unzipSync(new Uint8Array(wheel), { filter: (f) => f.name.endsWith(".so") });
  const { loadPyodide } = await loader();
  const create = (await import(pathToFileURL(path.join(dir, "pyodide.asm.mjs")).href)).default;
  const names = Object.keys(zip).sort();
  const minor = /\.cpython-3(\d+)-/.exec(names[0] ?? "")?.[1];
  if (!minor) throw new Error("no side modules in the numpy wheel");
  const sitePackages = `/lib/python3.${minor}/site-packages`;
  const sides = await Promise.all(
    names.map(async (name) => ({
      name,
      path: `${sitePackages}/${name}`,
      module: await WebAssembly.compile(zip[name]),
    })),
  );
  let placed = null;
  let tableStart = 0;
  const pyodide = await loadPyodide({
    indexURL: `${dir}/`,
    _makeSnapshot: true,
    createPyodideModule: withPreRun(create, (Module) => {
      tableStart = pickTableStart(Module.wasmTable.length);
      placed = placeSideModules(Module, sides, tableStart);
    }),
  });
  const site = path.posix.normalize(pyodide.runPython("import sysconfig; sysconfig.get_paths()['purelib']"));
  if (site !== sitePackages) throw new Error(`site-packages is ${site}, not ${sitePackages}`);
  const module = pyodide._module;
  const table0 = module.wasmTable.length;
  // loadPackage unpacks the files and dlopens each .so: every one is found already loaded.
  await pyodide.loadPackage(path.join(dir, entry.file_name), { messageCallback: () => {} });
  if (module.wasmTable.length !== table0) throw new Error("loadPackage loaded a side module not placed before start");
  pyodide.FS.mkdirTree("/home/pyodide/raytri");
  for (const [name, text] of files) pyodide.FS.writeFile(`/home/pyodide/raytri/${name}`, text);
  const modules = files.map(([n]) => `raytri.${n.replace(/\.py$/, "")}`).filter((m) => m !== "raytri.__init__");
  // One solve and one small fan, so nothing numpy imports lazily on first use is left to import.
  pyodide.runPython(`
import ${[...PRELOAD, ...NUMPY_IMPORTS].join(", ")}
import raytri, ${modules.join(", ")}
_s = json.dumps({"v1": [0, 0, 0], "v2": [2, 0, 0], "v3": [0, 2, 0], "P": [0.5, 0.5, 1.5], "r": [0.1, 0.1, -1]})
json.loads(raytri.web.solve(_s))
raytri.fan.fan_bytes(_s, numpy.array([[0.1, 0.1, -1.0], [0.0, 0.0, 1.0]]).tobytes())
del _s
`);
  // A function-table entry made after start-up and still set would not exist after a restore.
  let lastUsedSlot = module.wasmTable.length - 1;
  while (lastUsedSlot > 0 && module.wasmTable.get(lastUsedSlot) === null) lastUsedSlot--;
  if (lastUsedSlot >= table0) throw new Error(`importing set function-table slot ${lastUsedSlot}`);
  const handles = Object.entries(module.LDSO.loadedLibsByHandle)
    .filter(([h]) => h !== "0")
    .map(([h, dso]) => [Number(h), dso.name]);
  // pyodide.loadedPackages is hiwire entry 6, which makeMemorySnapshot requires to be {}.
  const loadedPackages = { ...pyodide.loadedPackages };
  for (const key of Object.keys(loadedPackages)) delete pyodide.loadedPackages[key];
  const image = pyodide.makeMemorySnapshot();
  Object.assign(pyodide.loadedPackages, loadedPackages);

  await rm(path.join(dir, SO_DIR), { recursive: true, force: true });
  await mkdir(path.join(dir, SO_DIR), { recursive: true });
  const sideModules = [];
  for (const { name, path: soPath } of sides) {
    const file = `${SO_DIR}/${name
      .replace(/^numpy\//, "")
      .replace(/\.cpython-.*\.so$/, "")
      .replaceAll("/", ".")}.wasm`;
    await writeFile(path.join(dir, file), zip[name]);
    sideModules.push({ path: soPath, file, bytes: zip[name].length, sha256: sha256(zip[name]) });
  }
  const meta = {
    format: FORMAT,
    pyodide: version,
    buildId,
    wheel: { file: entry.file_name, sha256: wheelSha256 },
    solver,
    sitePackages,
    sideModules,
    tableStart,
    layout: placed.layout,
    handles,
    lastUsedSlot,
    loadedPackages,
    snapshotBytes: image.length,
    snapshotSha256: sha256(image),
  };
  // The image first: a metadata file never names an image that is not there.
  await writeAtomic(path.join(dir, "numpy-snapshot.bin"), image);
  await writeAtomic(path.join(dir, "numpy-snapshot.json"), JSON.stringify(meta, null, 1));
  return { bytes: image.length, meta };
}

/** True when numpy-snapshot.json was made from this runtime, wheel and solver. */
async function upToDate(current) {
  try {
    const meta = JSON.parse(await readFile(path.join(dir, "numpy-snapshot.json"), "utf8"));
    const image = await readFile(path.join(dir, "numpy-snapshot.bin"));
    return (
      meta.format === FORMAT &&
      meta.buildId === current.buildId &&
      meta.wheel.sha256 === current.wheelSha256 &&
      meta.solver === current.solver &&
      image.length === meta.snapshotBytes
    );
  } catch {
    return false;
  }
}

/** Never throws: the page falls back to the plain snapshot or a normal start. */
export async function makeNumpySnapshotOrWarn({ ifStale = false } = {}) {
  try {
    const current = await inputs();
    if (ifStale && (await upToDate(current))) return "numpy-snapshot.bin is up to date";
    const t = performance.now();
    const { bytes } = await makeNumpySnapshot(current);
    return `numpy-snapshot.bin (${(bytes / 2 ** 20).toFixed(0)} MB, ${((performance.now() - t) / 1000).toFixed(1)} s)`;
  } catch (err) {
    // The worker refuses a stale or half-made file anyway; remove it so nothing downloads it.
    await rm(path.join(dir, "numpy-snapshot.json"), { force: true });
    console.warn(
      `\nmake-snapshot: WARNING: the numpy snapshot could not be made (${err?.stack ?? err}).\n` +
        "The page will start from the plain snapshot instead (about 1 s slower).\n",
    );
    return "no numpy snapshot";
  }
}

if (import.meta.url === pathToFileURL(process.argv[1] ?? "").href) {
  const ifStale = process.argv.includes("--if-stale");
  if (!ifStale) {
    const { bytes } = await makeSnapshot();
    console.log(`make-snapshot: public/pyodide/snapshot.bin (${(bytes / 2 ** 20).toFixed(0)} MB)`);
  }
  console.log(`make-snapshot: ${await makeNumpySnapshotOrWarn({ ifStale })}`);
}
