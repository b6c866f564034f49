#!/usr/bin/env node
// Solid mode's figures, part of `npm run bench` and runnable alone:
//   node scripts/bench-solid.mjs [--runs 3]   (prints each run and the spread min … max)
// The bunny's crossings per position of P (Python's own time in the worker), the voxel grid at
// 128³ and 256³ (click → grid on screen, and Python's share), and a 1,000,000-triangle binary STL
// (a UV sphere): opened, drawn (a simplified copy on a software renderer), voxelized at 64³,
// with the longest main-thread task meanwhile, which says whether the page froze.
import { pathToFileURL } from "node:url";
import { sphereStl } from "./sphere-stl.mjs";

const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
const BIG = sphereStl(501, 1000);
const BIG_FACES = BIG.readUInt32LE(80);

/** Runs solid mode's figures in `page` (test hooks on) against the app at `url`. */
export async function benchSolid(page, url) {
  await page.goto(`${url}#mode=solid&mesh=bunny&P=0,0.1,0&r=0.3,0.2,1`);
  await page.reload();
  await page.waitForFunction(() => window.__raytri.store.solid.value.crossings, undefined, { timeout: 120_000 });
  const crossingsMs = [];
  const closestMs = [];
  for (let i = 0; i < 30; i++) {
    const P = [-0.05 + 0.004 * i, 0.1, 0.01 * (i % 7)];
    await page.evaluate((P) => window.__raytri.actions.setScene({ P }), P);
    await page.waitForFunction((x) => window.__raytri.store.solid.value.crossings?.P[0] === x, P[0], {
      timeout: 60_000,
    });
    crossingsMs.push(await page.evaluate(() => window.__raytri.store.solid.value.crossings.seconds * 1000));
    await page.waitForFunction((x) => window.__raytri.store.solid.value.closest?.P[0] === x, P[0], {
      timeout: 60_000,
    });
    closestMs.push(await page.evaluate(() => window.__raytri.store.solid.value.closest.seconds * 1000));
  }
  await page.evaluate(() => {
    window.__longest = 0;
    new PerformanceObserver((list) => {
      for (const e of list.getEntries()) window.__longest = Math.max(window.__longest, e.duration);
    }).observe({ type: "longtask" });
  });
  await page.getByText("Voxelize", { exact: true }).first().click();
  const voxels = {};
  for (const n of [128, 256]) voxels[n] = await voxelize(page, n);

  await page.evaluate(() => (window.__longest = 0));
  // Served and picked in the page (setInputFiles would itself freeze the page while it decodes 50 MB).
  await page.route("**/__sphere.stl", (route) => route.fulfill({ body: BIG, contentType: "model/stl" }));
  const start = Date.now();
  await page.evaluate(async () => {
    const blob = await (await fetch("./__sphere.stl")).blob();
    const picked = new DataTransfer();
    picked.items.add(new File([blob], "sphere.stl", { type: "model/stl" }));
    const input = document.querySelector('[data-testid="solid-file"]');
    input.files = picked.files;
    input.dispatchEvent(new Event("change", { bubbles: true }));
  });
  await page.waitForFunction((m) => window.__raytri.store.solid.value.mesh?.indices.length === 3 * m, BIG_FACES, {
    timeout: 300_000,
  });
  const openMs = Date.now() - start;
  // Drawn: the whole mesh on a GPU at once, or a simplified copy's final form on a software one.
  await page.waitForFunction(
    () => {
      const note = document.querySelector('[data-testid="solid-drawn"]');
      return window.__raytri.view.solidDrawnFaces() > 0 && (note.hidden || note.dataset.final === "true");
    },
    undefined,
    { timeout: 300_000 },
  );
  const drawnMs = Date.now() - start;
  const drawnFaces = await page.evaluate(() => window.__raytri.view.solidDrawnFaces());
  const openLongest = await page.evaluate(() => window.__longest);
  const big = await voxelize(page, 64);
  return {
    bunny_crossings_ms: Number(median(crossingsMs).toFixed(2)),
    bunny_closest_ms: Number(median(closestMs).toFixed(2)),
    voxelize_128_ms: voxels[128].wall,
    voxelize_128_python_ms: voxels[128].python,
    voxelize_256_ms: voxels[256].wall,
    voxelize_256_python_ms: voxels[256].python,
    voxelize_256_longest_task_ms: voxels[256].longest,
    stl_1m_open_ms: openMs,
    stl_1m_drawn_ms: drawnMs,
    stl_1m_drawn_faces: drawnFaces,
    stl_1m_voxelize_64_ms: big.wall,
    stl_1m_longest_task_ms: Math.round(Math.max(openLongest, big.longest)),
  };
}

/** Click → grid on screen at n³, Python's share, and the longest main-thread task meanwhile. */
async function voxelize(page, n) {
  await page.getByTestId("voxel-n").fill(String(n));
  await page.evaluate(() => (window.__longest = 0));
  const t = Date.now();
  await page.getByTestId("voxelize").click();
  await page.waitForFunction(
    (n) => document.querySelector('[data-testid="voxel-status"]')?.textContent?.startsWith(`${n}³ grid`),
    n,
    { timeout: 300_000 },
  );
  // On screen: the squares are built in a worker and drawn when they arrive.
  await page.waitForFunction(() => window.__raytri.view.voxelTriangles() > 0, undefined, { timeout: 300_000 });
  await page.evaluate(() => new Promise((done) => requestAnimationFrame(() => setTimeout(done))));
  const python = Number(await page.getByTestId("voxel-status").getAttribute("data-ms"));
  const longest = Math.round(await page.evaluate(() => window.__longest));
  return { wall: Date.now() - t, python: Math.round(python), longest };
}

/** The table rows (name, value, what) for these figures. */
export function solidRows(f) {
  const big = BIG_FACES.toLocaleString("en-US");
  return [
    [
      "bunny_crossings_ms",
      f.bunny_crossings_ms,
      "solid mode: crossings of the ray with the bunny (3,674 triangles), Python in the worker (median of 30 positions of P)",
    ],
    [
      "bunny_closest_ms",
      f.bunny_closest_ms,
      "the same positions: the nearest point of the bunny to P and its signed distance, Python in the worker",
    ],
    [
      "voxelize_128_ms",
      f.voxelize_128_ms,
      `the bunny at 128³: click → grid on screen (Python ${f.voxelize_128_python_ms} ms of it)`,
    ],
    ["voxelize_256_ms", f.voxelize_256_ms, `the same at 256³ (Python ${f.voxelize_256_python_ms} ms)`],
    [
      "voxelize_256_longest_task_ms",
      f.voxelize_256_longest_task_ms,
      "the longest main-thread task meanwhile (a drag waits this long at worst)",
    ],
    ["stl_1m_open_ms", f.stl_1m_open_ms, `a ${big}-triangle binary STL: picker → mesh read by Python`],
    [
      "stl_1m_drawn_ms",
      f.stl_1m_drawn_ms,
      `picker → drawn (${f.stl_1m_drawn_faces.toLocaleString("en-US")} faces drawn: a copy on a software renderer)`,
    ],
    ["stl_1m_voxelize_64_ms", f.stl_1m_voxelize_64_ms, "that mesh voxelized at 64³: click → grid on screen"],
    [
      "stl_1m_longest_task_ms",
      f.stl_1m_longest_task_ms,
      "the longest main-thread task meanwhile (the page's worst freeze)",
    ],
  ];
}

if (import.meta.url === pathToFileURL(process.argv[1]).href) {
  const { chromium } = await import("playwright-core");
  const { args, executablePath } = await import("./chromium.mjs");
  const { serveDist } = await import("./serve-dist.mjs");
  const runs = Number(process.argv[process.argv.indexOf("--runs") + 1]) || 3;
  const server = await serveDist();
  const browser = await chromium.launch({ executablePath, args });
  const all = [];
  for (let i = 0; i < runs; i++) {
    const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });
    await context.addInitScript(() => Object.assign(window, { __raytriHooks: true }));
    all.push(await benchSolid(await context.newPage(), server.url));
    await context.close();
    // each run as it ends: a later run that fails loses nothing
    console.error(`bench-solid: run ${i + 1} of ${runs}: ${JSON.stringify(all[i])}`);
  }
  await browser.close();
  await server.close();
  console.log("| figure | runs | min … max | what |\n|---|---|---:|---|");
  for (const [name, , what] of solidRows(all[0])) {
    const values = all.map((f) => f[name]);
    console.log(`| ${name} | ${values.join(", ")} | ${Math.min(...values)} … ${Math.max(...values)} | ${what} |`);
  }
  console.log(JSON.stringify(all));
}
