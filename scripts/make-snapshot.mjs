#!/usr/bin/env node
// Writes public/pyodide/snapshot.bin: Pyodide's memory after Python has started, with the
// standard-library modules that loading numpy, numpy itself and py/raytri import already
// imported. The worker restores it instead of booting Python (about 0.6 s instead of 2.3 s on
// the project's machines), then loads numpy as usual: numpy cannot be inside, because a
// snapshot holds the wasm memory, not the wasm instances of numpy's compiled extensions.
// The worker falls back to a normal start if the file is missing or does not match the runtime.
// Run by setup-pyodide.mjs (npm install); also: node scripts/make-snapshot.mjs
import { writeFile, rename } from "node:fs/promises";
import path from "node:path";
import { fileURLToPath, pathToFileURL } from "node:url";

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "..");
const dir = path.join(root, "public", "pyodide");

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

export async function makeSnapshot() {
  const { loadPyodide } = await import(pathToFileURL(path.join(dir, "pyodide.mjs")).href);
  const pyodide = await loadPyodide({ indexURL: `${dir}/`, _makeSnapshot: true });
  pyodide.runPython(`import ${PRELOAD.join(", ")}`);
  const image = pyodide.makeMemorySnapshot();
  const file = path.join(dir, "snapshot.bin");
  await writeFile(`${file}.part`, image);
  await rename(`${file}.part`, file);
  return { file, bytes: image.length };
}

if (import.meta.url === pathToFileURL(process.argv[1] ?? "").href) {
  const { bytes } = await makeSnapshot();
  console.log(`make-snapshot: public/pyodide/snapshot.bin (${(bytes / 2 ** 20).toFixed(0)} MB)`);
}
