#!/usr/bin/env node
// Lays out the Pyodide runtime and the numpy wheel in public/pyodide/ (git-ignored), so the
// app is served, built and tested from local files only, and makes the start-up memory
// snapshots from them (make-snapshot.mjs). Runs on `npm install` (postinstall).
//
// The numpy wheel is not on npm: it comes from $PYODIDE_MIRROR when set (a folder holding the
// official file), otherwise from Pyodide's CDN. Either way its sha256 must match the entry in
// node_modules/pyodide/pyodide-lock.json, or nothing is installed.
import { createHash } from "node:crypto";
import { copyFile, mkdir, readFile, rename, stat, writeFile } from "node:fs/promises";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { makeNumpySnapshotOrWarn, makeSnapshot } from "./make-snapshot.mjs";

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "..");
const pkgDir = path.join(root, "node_modules", "pyodide");
const outDir = path.join(root, "public", "pyodide");
const RUNTIME = ["pyodide.mjs", "pyodide.asm.mjs", "pyodide.asm.wasm", "python_stdlib.zip", "pyodide-lock.json"];
const PACKAGES = ["numpy"];

function fail(message) {
  console.error(`\nsetup-pyodide: ${message}\n`);
  process.exit(1);
}

const sha256 = (buf) => createHash("sha256").update(buf).digest("hex");

async function exists(file) {
  try {
    await stat(file);
    return true;
  } catch {
    return false;
  }
}

async function fetchWheel(fileName, version) {
  const mirror = process.env.PYODIDE_MIRROR;
  if (mirror) {
    const source = path.resolve(process.cwd(), mirror, fileName);
    if (!(await exists(source))) {
      fail(
        `PYODIDE_MIRROR=${mirror} has no ${fileName}. Point it at a folder holding that file, or unset it to download from Pyodide's CDN.`,
      );
    }
    return { bytes: await readFile(source), from: source };
  }
  const url = `https://cdn.jsdelivr.net/pyodide/v${version}/full/${fileName}`;
  let response;
  try {
    response = await fetch(url);
  } catch (err) {
    fail(
      `could not download ${url} (${err.cause?.code ?? err.message}). Offline? Set PYODIDE_MIRROR to a folder holding ${fileName}.`,
    );
  }
  if (!response.ok)
    fail(`downloading ${url} answered HTTP ${response.status}. Set PYODIDE_MIRROR to a folder holding ${fileName}.`);
  return { bytes: Buffer.from(await response.arrayBuffer()), from: url };
}

async function installPackage(name, lock, version) {
  const entry = lock.packages[name];
  if (!entry) fail(`pyodide-lock.json has no package "${name}".`);
  const dest = path.join(outDir, entry.file_name);
  if ((await exists(dest)) && sha256(await readFile(dest)) === entry.sha256)
    return `${entry.file_name} (already in place)`;
  const { bytes, from } = await fetchWheel(entry.file_name, version);
  const got = sha256(bytes);
  if (got !== entry.sha256) {
    fail(
      `${entry.file_name} from ${from} has sha256 ${got}, but pyodide-lock.json (pyodide ${version}) expects ${entry.sha256}. Refusing it: fetch the official file for pyodide ${version} again.`,
    );
  }
  // Write then rename, so an interrupted install never leaves a half file that looks complete.
  await writeFile(`${dest}.part`, bytes);
  await rename(`${dest}.part`, dest);
  return `${entry.file_name} (sha256 ok, from ${from})`;
}

async function main() {
  if (!(await exists(path.join(pkgDir, "package.json"))))
    fail("node_modules/pyodide is missing: run `npm install` first.");
  const { version } = JSON.parse(await readFile(path.join(pkgDir, "package.json"), "utf8"));
  const lock = JSON.parse(await readFile(path.join(pkgDir, "pyodide-lock.json"), "utf8"));
  await mkdir(outDir, { recursive: true });
  for (const file of RUNTIME) await copyFile(path.join(pkgDir, file), path.join(outDir, file));
  const done = [];
  for (const name of PACKAGES) done.push(await installPackage(name, lock, version));
  console.log(`setup-pyodide: pyodide ${version} runtime and ${done.join(", ")} in public/pyodide/`);
  // Made after every copy: a snapshot only restores into the very runtime that made it. Neither
  // may fail the install: without them the page starts the slower way.
  try {
    const { bytes } = await makeSnapshot();
    console.log(`setup-pyodide: start-up snapshot public/pyodide/snapshot.bin (${(bytes / 2 ** 20).toFixed(0)} MB)`);
  } catch (err) {
    console.warn(
      `setup-pyodide: WARNING: no plain start-up snapshot (${err?.message ?? err}); the page boots Python instead`,
    );
  }
  console.log(`setup-pyodide: ${await makeNumpySnapshotOrWarn()}`);
}

await main();
