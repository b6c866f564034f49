// numpy's compiled extensions (.so side modules) placed in Pyodide before Python starts, shared by
// the maker of the numpy snapshot (scripts/make-snapshot.mjs, in Node) and the worker that
// restores it (snapshot-restore.ts), so both run the very same placement code.
//
// A memory snapshot holds only the linear memory, not the wasm instances of side modules. Before
// the C runtime starts, Emscripten gives a side module its memory by bumping a pointer from
// __heap_base and its function-table slots by growing the table, so instantiating the same modules
// in the same order from the same table length in a preRun hook gives each one the same memory and
// table base both times; the restored heap then overwrites whatever their constructors wrote.
// This relies on Pyodide 314.0.4's Emscripten internals (newDSO, loadWebAssemblyModule, LDSO,
// wasmTable, _emscripten_get_sbrk_ptr): the metadata's build id pins the runtime.

/** Snapshot metadata format; a worker refuses any other. */
export const FORMAT = 1;

/**
 * A table start above where the runtime reaches preRun (Node and Chromium differ by a slot or
 * two), rounded, so a snapshot made in Node restores in a browser.
 * @param {number} length the table's length at preRun
 */
export const pickTableStart = (length) => Math.ceil((length + 256) / 1024) * 1024;

/**
 * Instantiates the side modules as dlopen(RTLD_LOCAL) would, in the given order, from a fixed
 * table start; returns where each one landed and the DSO records by path.
 * @param {any} Module Emscripten's module object, inside a preRun hook
 * @param {{ path: string, module: WebAssembly.Module }[]} sides
 * @param {number} tableStart
 */
export function placeSideModules(Module, sides, tableStart) {
  const sbrk = Module._emscripten_get_sbrk_ptr() >>> 2;
  const table = Module.wasmTable;
  if (table.length > tableStart) throw new Error(`the table is already ${table.length} long (start ${tableStart})`);
  table.grow(tableStart - table.length);
  /** @type {[string, number, number][]} */
  const layout = [];
  /** @type {Record<string, any>} */
  const dsos = {};
  for (const { path, module } of sides) {
    layout.push([path, Module.HEAPU32[sbrk], table.length]);
    const dso = Module.newDSO(path, undefined, "loading");
    dso.refcount = Infinity; // never unloaded: the snapshot's heap refers to it
    dso.global = false;
    dso.exports = Module.loadWebAssemblyModule(module, { global: false, nodelete: true }, path, {});
    dsos[path] = dso;
  }
  layout.push(["end", Module.HEAPU32[sbrk], table.length]);
  return { layout, dsos };
}

/**
 * An extra preRun hook through loadPyodide's public createPyodideModule option.
 * @param {(settings: any) => any} create the default export of pyodide.asm.mjs
 * @param {(Module: any, settings: any) => void} hook
 */
export function withPreRun(create, hook) {
  return (/** @type {any} */ settings) => {
    const before = settings.preRun == null ? [] : [].concat(settings.preRun);
    settings.preRun = [...before, (/** @type {any} */ Module) => hook(Module, settings)];
    return create(settings);
  };
}

/**
 * sha256 of the solver's files as shipped (name and text of each, sorted by name): a snapshot
 * whose raytri was imported from other files is refused.
 * @param {[string, string][]} files
 * @returns {Promise<string>}
 */
export async function solverHash(files) {
  const text = [...files]
    .sort(([a], [b]) => (a < b ? -1 : a > b ? 1 : 0))
    .map(([name, body]) => `${name}\u0000${body}\u0000`)
    .join("");
  const digest = await crypto.subtle.digest("SHA-256", new TextEncoder().encode(text));
  return [...new Uint8Array(digest)].map((b) => b.toString(16).padStart(2, "0")).join("");
}
