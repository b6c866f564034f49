#!/usr/bin/env node
// npm run bench: start-up, drag latency, memory and throughput of the built app, measured in
// headless Chromium against dist/ served by sirv with precompressed brotli/gzip files
// (scripts/serve-dist.mjs). Prints a table, then as its last line one JSON object.
// A script, not a test: the figures go to README and the closing note, not into assertions.
//   node scripts/bench.mjs [--runs 5]
import { execSync } from "node:child_process";
import { existsSync, readdirSync, statSync } from "node:fs";
import { cpus, loadavg, totalmem } from "node:os";
import { join } from "node:path";
import { chromium } from "playwright-core";
import { args as chromiumArgs, executablePath } from "./chromium.mjs";
import { serveDist } from "./serve-dist.mjs";
import { benchSolid, solidRows } from "./bench-solid.mjs";

const RUNS = Number(process.argv[process.argv.indexOf("--runs") + 1]) || 5;
const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
const percentile = (xs, p) => [...xs].sort((a, b) => a - b)[Math.min(xs.length - 1, Math.floor(p * xs.length))];

/** Newest modification time under a folder (to rebuild only when a source changed). */
function newest(dir) {
  let t = 0;
  for (const name of readdirSync(dir)) {
    const path = join(dir, name);
    const s = statSync(path);
    t = Math.max(t, s.isDirectory() ? newest(path) : s.mtimeMs);
  }
  return t;
}
const built = existsSync("dist/index.html") && existsSync("dist/pyodide/pyodide.asm.wasm.br");
if (!built || statSync("dist/index.html").mtimeMs < Math.max(newest("web"), newest("py/raytri"))) {
  console.error("bench: building dist/ …");
  execSync("npm run build", { stdio: ["ignore", "ignore", "inherit"] });
}

// The floor: the same Pyodide files and numpy, nothing else (main thread, no app code).
const FLOOR_PAGE = `<!doctype html><meta charset="utf-8"><title>floor</title>
<script type="module">
import { loadPyodide } from "./pyodide/pyodide.mjs";
const pyodide = await loadPyodide({ indexURL: new URL("./pyodide/", location.href).href, packages: ["numpy"] });
pyodide.runPython("import numpy");
window.__floorDone = performance.now();
</script>`;

const server = await serveDist({ pages: { "/__floor.html": FLOOR_PAGE } });
const browser = await chromium.launch({ executablePath, args: chromiumArgs });
const chromiumVersion = browser.version();
const viewport = { width: 1280, height: 800 };

/** ms from navigation start until `fn` is truthy in the page (polled every frame). */
const until = (page, fn) =>
  page.waitForFunction(fn, undefined, { polling: "raf", timeout: 120_000 }).then((h) => h.jsonValue());
const ANSWERED = () => document.querySelector('[data-testid="verdict"][data-current="true"]') && performance.now();
const DRAGGABLE = () => window.__raytri?.view?.screenPosition("v2") && performance.now();
/** After DRAGGABLE: when the page next runs a task after a frame (the view's first frame drawn),
 * i.e. when a press on a handle would be handled. */
const AFTER_FRAME = () => new Promise((done) => requestAnimationFrame(() => setTimeout(() => done(performance.now()))));

async function floorLoad() {
  const context = await browser.newContext({ viewport });
  const page = await context.newPage();
  await page.goto(`${server.url}__floor.html`);
  const ms = await until(page, () => window.__floorDone);
  await context.close();
  return ms;
}

/** A context whose pages have the test hooks (window.__raytri) switched on. */
async function hookedContext() {
  const context = await browser.newContext({ viewport });
  await context.addInitScript(() => Object.assign(window, { __raytriHooks: true }));
  return context;
}

/** How the worker started (snapshot-restore.ts) and its wasm heap once ready. */
async function workerStart(page) {
  const worker = page.workers().find((w) => w.url().includes("worker"));
  return worker.evaluate(() => ({ ...self.__raytriStart, wasmBytes: self.__raytriMemory().wasmBytes }));
}

/** Every file a load fetched: URL → who asked (page/worker or the service worker's precache). */
function recordFetches(context) {
  const fetched = new Map();
  context.on("requestfinished", (r) => {
    const url = new URL(r.url());
    if (url.origin === new URL(server.url).origin && !fetched.has(url.pathname))
      fetched.set(url.pathname, r.serviceWorker() ? "precache" : "start-up");
  });
  return fetched;
}

/**
 * A cold load, then a warm one in the same context. `plain`: with the numpy snapshot refused,
 * so the worker starts the way it did before it existed (plain snapshot, then numpy's wheel).
 */
async function appLoads({ plain = false, fetched = null } = {}) {
  const context = await hookedContext();
  if (plain) await context.route("**/numpy-snapshot.json", (route) => route.fulfill({ status: 404 }));
  const files = recordFetches(context);
  const page = await context.newPage();
  // Polled from the first byte on: "load" waits for the KaTeX fonts, long after the view is up.
  await page.goto(server.url, { waitUntil: "commit" });
  await until(page, DRAGGABLE);
  const interactive = await page.evaluate(AFTER_FRAME);
  const cold = await until(page, ANSWERED);
  const startMs = await page.evaluate(() => window.__raytri.store.engine.value.startMs);
  const coldStart = await workerStart(page);
  const second = await context.newPage();
  await second.goto(server.url, { waitUntil: "commit" });
  const warm = await until(second, ANSWERED);
  const warmStart = await workerStart(second);
  if (fetched) for (const [k, v] of files) fetched.set(k, v);
  await context.close();
  return { cold, warm, interactive, startMs, coldStart, warmStart };
}

const floors = [];
const loads = [];
const plains = [];
const firstVisit = new Map();
for (let i = 0; i < RUNS; i++) {
  floors.push(await floorLoad());
  loads.push(await appLoads({ fetched: i === 0 ? firstVisit : null }));
  plains.push(await appLoads({ plain: true }));
  console.error(
    `bench: load ${i + 1}/${RUNS}: floor ${floors.at(-1).toFixed(0)} ms, app ${loads.at(-1).cold.toFixed(0)} ms ` +
      `(${loads.at(-1).coldStart.path}), warm ${loads.at(-1).warm.toFixed(0)} ms; plain path ${plains.at(-1).cold.toFixed(0)} / ${plains.at(-1).warm.toFixed(0)} ms`,
  );
}

// Drag: 600 real pointer moves at 60 Hz; latency from each move to the first Python answer in
// the DOM for that scene or a later one; dropped frames and long tasks meanwhile.
const context = await hookedContext();
const page = await context.newPage();
await page.goto(server.url);
await until(page, ANSWERED);
await page.evaluate(() => {
  const probe = { moves: [], answers: [], frames: [], longTasks: 0, recording: false };
  window.__probe = probe;
  const key = () => JSON.stringify(window.__raytri.store.scene.value);
  window.addEventListener(
    "pointermove",
    () => probe.recording && probe.moves.push({ t: performance.now(), scene: key() }),
  );
  const verdict = document.querySelector('[data-testid="verdict"]');
  new MutationObserver(() => {
    if (probe.recording && verdict.dataset.current === "true")
      probe.answers.push({ t: performance.now(), scene: verdict.dataset.scene });
  }).observe(verdict, { attributes: true, attributeFilter: ["data-scene", "data-current"] });
  new PerformanceObserver((list) => {
    if (probe.recording) probe.longTasks += list.getEntries().filter((e) => e.duration > 50).length;
  }).observe({ type: "longtask" });
  const frame = (t) => {
    if (probe.recording) probe.frames.push(t);
    requestAnimationFrame(frame);
  };
  requestAnimationFrame(frame);
});
const texBefore = await page.evaluate(() => ({ ...window.__raytri.tex }));
const quality = await page.evaluate(() => window.__raytri.view.quality);
const start = await page.evaluate(() => window.__raytri.view.screenPosition("v2"));
await page.mouse.move(start.x, start.y);
await page.mouse.down();
await page.evaluate(() => (window.__probe.recording = true));
const t0 = Date.now();
for (let i = 1; i <= 600; i++) {
  const a = (i / 600) * 4 * Math.PI;
  await page.mouse.move(start.x + 80 * Math.sin(a), start.y - 30 * (1 - Math.cos(a)));
  const wait = t0 + (i * 1000) / 60 - Date.now();
  if (wait > 0) await new Promise((r) => setTimeout(r, wait));
}
await page.waitForTimeout(500);
const probe = await page.evaluate(() => {
  window.__probe.recording = false;
  return window.__probe;
});
await page.mouse.up();
const texAfter = await page.evaluate(() => ({ ...window.__raytri.tex }));
const tex = Object.fromEntries(["renders", "patched"].map((k) => [k, texAfter[k] - texBefore[k]]));
const latencies = [];
for (const [i, move] of probe.moves.entries()) {
  const later = new Set(probe.moves.slice(i).map((m) => m.scene));
  const answer = probe.answers.find((a) => a.t >= move.t && later.has(a.scene));
  if (answer) latencies.push(answer.t - move.t);
}
const FRAME = 1000 / 60;
let framesDropped = 0;
for (let i = 1; i < probe.frames.length; i++)
  framesDropped += Math.max(0, Math.round((probe.frames[i] - probe.frames[i - 1]) / FRAME) - 1);

// Leak: 10,000 solves through the worker; JS heap after GC, wasm heap and Python's live blocks.
const cdp = await context.newCDPSession(page);
const jsHeap = async () => {
  await cdp.send("HeapProfiler.collectGarbage");
  return (await cdp.send("Runtime.getHeapUsage")).usedSize;
};
const worker = page.workers().find((w) => w.url().includes("worker"));
const pyMemory = () => worker.evaluate(() => self.__raytriMemory());
const solveMany = (n) =>
  page.evaluate(async (n) => {
    for (let i = 0; i < n; i++) {
      const z = 1 + (i % 97) / 50;
      await window.__raytri.solver.ask({
        v1: [0, 0, 0],
        v2: [2, 0, 0],
        v3: [0, 2, 0],
        P: [0.5, 0.5, z],
        r: [0.1, (i % 13) / 20, -1],
      });
    }
  }, n);
await solveMany(500); // warm-up
const before = { js: await jsHeap(), ...(await pyMemory()) };
await solveMany(10_000);
const after = { js: await jsHeap(), ...(await pyMemory()) };
const leak = {
  solves: 10_000,
  js_heap_bytes: after.js - before.js,
  wasm_heap_bytes: after.wasmBytes - before.wasmBytes,
  python_blocks: after.pythonBlocks - before.pythonBlocks,
};

// Throughput: the 100,000-ray fan (numpy in the worker) vs three.js Ray.intersectTriangle.
await page.goto(`${server.url}#mode=fan&rays=100000`);
await page.reload();
const batchMs = [];
for (let i = 0; i < 3; i++) {
  await page.waitForFunction(
    () => document.querySelector('[data-testid="fan"][data-current="true"][data-count="100000"]'),
    undefined,
    { timeout: 120_000 },
  );
  batchMs.push(await page.evaluate(() => window.__raytri.store.fan.value.ms));
  await page.evaluate((i) => window.__raytri.actions.setScene({ P: [0.5 + 0.01 * (i + 1), 0.5, 1.5] }), i);
}
const js = [];
for (let i = 0; i < 3; i++)
  js.push(
    await page.evaluate(
      () => window.__raytri.bench.threeRaysPerSecond(window.__raytri.store.scene.value, 100_000).raysPerSecond,
    ),
  );

const solid = await benchSolid(page, server.url);

await browser.close();
await server.close();

const cold = median(loads.map((l) => l.cold));
const floor = median(floors);
const paths = [...new Set(loads.flatMap((l) => [l.coldStart.path, l.warmStart.path]))];
const figures = {
  start_path: paths.join(" + "),
  restore_ms: Math.round(median(loads.map((l) => l.warmStart.restoreMs))),
  floor_ms: Math.round(floor),
  cold_ms: Math.round(cold),
  cold_ratio: Number((cold / floor).toFixed(3)),
  warm_ms: Math.round(median(loads.map((l) => l.warm))),
  interactive_ms: Math.round(median(loads.map((l) => l.interactive))),
  plain_cold_ms: Math.round(median(plains.map((l) => l.cold))),
  plain_warm_ms: Math.round(median(plains.map((l) => l.warm))),
  worker_wasm_bytes: median(loads.map((l) => l.warmStart.wasmBytes)),
  plain_worker_wasm_bytes: median(plains.map((l) => l.warmStart.wasmBytes)),
  drag_p50_ms: Number(percentile(latencies, 0.5).toFixed(1)),
  drag_p95_ms: Number(percentile(latencies, 0.95).toFixed(1)),
  frames_dropped: framesDropped,
  long_tasks: probe.longTasks,
  leak,
  batch_rays_per_s: Math.round(100_000 / (median(batchMs) / 1000)),
  js_rays_per_s: Math.round(median(js)),
  ...solid,
};

const drawing = quality.software
  ? `software WebGL (${quality.renderer.match(/SwiftShader|llvmpipe|softpipe/i)?.[0] ?? quality.renderer.slice(0, 60)}): no MSAA, ${quality.movingRatio}× pixels while moving, ${quality.restRatio}× at rest`
  : `GPU WebGL (${quality.renderer.slice(0, 60)})`;
const machine = `${cpus().length} × ${cpus()[0]?.model.trim()}, ${(totalmem() / 2 ** 30).toFixed(0)} GB, load average ${loadavg()[0].toFixed(1)}; headless Chromium ${chromiumVersion}; ${drawing}`;
const rows = [
  ["floor_ms", figures.floor_ms, "bare page: Pyodide + numpy + import numpy (median of " + RUNS + " cold loads)"],
  ["cold_ms", figures.cold_ms, "the app: navigation → first Python answer on screen (median)"],
  ["cold_ratio", figures.cold_ratio, "cold_ms / floor_ms"],
  ["warm_ms", figures.warm_ms, "second load in the same context (HTTP cache)"],
  ["interactive_ms", figures.interactive_ms, "navigation → a handle can be dragged"],
  ["start_path", figures.start_path, "how the worker started Python (snapshot-restore.ts)"],
  ["restore_ms", figures.restore_ms, "loadPyodide of that path in the worker, warm (median)"],
  [
    "plain_cold_ms",
    figures.plain_cold_ms,
    "the app with the numpy snapshot refused (plain snapshot, then numpy's wheel)",
  ],
  ["plain_warm_ms", figures.plain_warm_ms, "the same, second load"],
  ["worker_wasm_bytes", figures.worker_wasm_bytes, "Pyodide's wasm memory once ready"],
  ["plain_worker_wasm_bytes", figures.plain_worker_wasm_bytes, "the same on the plain path"],
  ["drag_p50_ms", figures.drag_p50_ms, `pointer move → Python's value in the DOM (${latencies.length} of 600 moves)`],
  ["drag_p95_ms", figures.drag_p95_ms, ""],
  [
    "frames_dropped",
    figures.frames_dropped,
    `during the drag (${probe.frames.length} frames; equations: ${tex.patched} numbers-only updates, ${tex.renders} full renders)`,
  ],
  ["long_tasks", figures.long_tasks, "main-thread tasks > 50 ms during the drag"],
  ["leak.js_heap_bytes", leak.js_heap_bytes, "JS heap growth over 10,000 solves (after GC)"],
  ["leak.wasm_heap_bytes", leak.wasm_heap_bytes, "Pyodide wasm memory growth"],
  ["leak.python_blocks", leak.python_blocks, "Python's allocated blocks growth"],
  [
    "batch_rays_per_s",
    figures.batch_rays_per_s,
    `numpy intersect_many, 100,000 rays in the worker (${median(batchMs).toFixed(0)} ms)`,
  ],
  ["js_rays_per_s", figures.js_rays_per_s, "three.js Ray.intersectTriangle loop, same rays, main thread"],
  ...solidRows(figures),
];
console.log(`\nRay–Triangle Lab benchmark — ${machine}\n`);
console.log("| figure | value | what |\n|---|---:|---|");
for (const [name, value, what] of rows) console.log(`| ${name} | ${value} | ${what} |`);

// What a first visit downloads (one cold load, the service worker's precache included), by file:
// as stored and as sent (the .br the build writes, when the server has one).
const size = (file) => (existsSync(file) ? statSync(file).size : null);
const kb = (n) => (n === null ? "–" : (n / 1024).toFixed(0));
const visit = [...firstVisit].map(([pathname, who]) => {
  const file = join("dist", decodeURIComponent(pathname === "/" ? "/index.html" : pathname));
  const raw = size(file);
  return { pathname, who, raw, br: size(`${file}.br`) ?? raw };
});
visit.sort((a, b) => (b.raw ?? 0) - (a.raw ?? 0));
console.log("\nFirst visit, by file (KiB):\n\n| file | fetched by | raw | brotli |\n|---|---|---:|---:|");
for (const v of visit) console.log(`| ${v.pathname} | ${v.who} | ${kb(v.raw)} | ${kb(v.br)} |`);
for (const who of ["start-up", "precache"]) {
  const some = visit.filter((v) => v.who === who);
  const sum = (k) => some.reduce((t, v) => t + (v[k] ?? 0), 0);
  console.log(`| **${who}, ${some.length} files** | | ${kb(sum("raw"))} | ${kb(sum("br"))} |`);
}
figures.first_visit_kib = Object.fromEntries(
  ["start-up", "precache"].map((who) => {
    const some = visit.filter((v) => v.who === who);
    return [
      who,
      {
        raw: Math.round(some.reduce((t, v) => t + (v.raw ?? 0), 0) / 1024),
        br: Math.round(some.reduce((t, v) => t + (v.br ?? 0), 0) / 1024),
      },
    ];
  }),
);
console.log("");
console.log(JSON.stringify(figures));
