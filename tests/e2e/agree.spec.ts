// Browser and CPython agree: 1,000 seeded random scenes solved by the worker (Pyodide, through
// the app's own pipeline) and by CPython (.venv, the same py/raytri files, the same numpy
// 2.4.3) give the same raytri.web.solve answer.
//
// "The same": every verdict (ok/error, status, boundary, behind, closest's status and region)
// is identical; inputs and what is computed from them by single IEEE operations (matrix, rhs,
// e12, e13, n) are bit-identical; α, u, v differ by at most 1/16 of the rounding bound
// `tolerance` the solver itself reports (the bound is K = 16 times the first-order error
// estimate, so this allows one estimate's worth of difference); everything derived from the
// inverse (the inverse, det, cond, the points, closest's numbers) within the same
// first-order rounding estimate. Why not bit-identical: Pyodide's numpy links a different
// BLAS/LAPACK build (and libm) than the CPython wheel, so the 3×3 LU factorization and the
// products round differently in the last bits.
import { spawnSync } from "node:child_process";
import { expect, test } from "./test";
import { openApp, pageErrors, prng, type Scene, type Vec3 } from "./app";

test.afterEach(({ page }) => expect(pageErrors(page)).toEqual([]));

const EPS = 2 ** -52;

export function randomScenes(count: number, seed = 5): Scene[] {
  const rand = prng(seed);
  const kinds = [
    () => Math.round((rand() - 0.5) * 20), // integers
    () => Math.round((rand() - 0.5) * 100) / 10, // decimals such as 0.1
    () => (rand() - 0.5) * 20, // any double
  ];
  const scenes: Scene[] = [];
  while (scenes.length < count) {
    const num = kinds[scenes.length % 3]!;
    const vec = (): Vec3 => [num(), num(), num()];
    const [v1, v2, P] = [vec(), vec(), vec()];
    let v3 = vec();
    let r = vec();
    const special = rand();
    const sub = (a: Vec3, b: Vec3): Vec3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
    if (special < 0.1)
      r = sub([v1, v2, v3][Math.floor(rand() * 3)]!, P); // aimed at a vertex
    else if (special < 0.15)
      r = sub([(v1[0] + v2[0]) / 2, (v1[1] + v2[1]) / 2, (v1[2] + v2[2]) / 2], P); // an edge
    else if (special < 0.18)
      v3 = [2 * v2[0] - v1[0], 2 * v2[1] - v1[1], 2 * v2[2] - v1[2]]; // degenerate
    else if (special < 0.21) r = sub(v2, v1); // parallel to the plane
    if (r.every((x) => x === 0)) continue;
    scenes.push({ v1, v2, v3, P, r });
  }
  return scenes;
}

type Answer = Record<string, unknown> & { ok: boolean };
type Dict = Record<string, unknown>;

function cpython(scenes: Scene[]): Answer[] {
  const script =
    "import json, sys\nsys.path.insert(0, 'py')\nfrom raytri.web import solve\n" +
    "print(json.dumps([json.loads(solve(json.dumps(s))) for s in json.load(sys.stdin)]))";
  const run = spawnSync(".venv/bin/python", ["-c", script], {
    input: JSON.stringify(scenes),
    encoding: "utf8",
    maxBuffer: 256 * 1024 * 1024,
  });
  if (run.status !== 0) throw new Error(`CPython failed: ${run.stderr}`);
  return JSON.parse(run.stdout) as Answer[];
}

const flat = (x: unknown): number[] => (Array.isArray(x) ? x.flat(2) : [x]) as number[];
const norm = (v: readonly number[]) => Math.hypot(...v);
const maxAbs = (v: readonly number[]) => Math.max(...v.map(Math.abs));

/** Worst |difference| / allowed over one answer; ≤ 1 means "the same". Verdicts must be equal. */
function compare(scene: Scene, web: Answer, py: Answer): number {
  expect(web.ok).toBe(py.ok);
  if (!web.ok) {
    expect(web.error).toBe(py.error);
    return 0;
  }
  const [wi, pi] = [web.intersect as Dict, py.intersect as Dict];
  for (const key of ["status", "boundary", "behind", "matrix", "rhs", "e12", "e13", "normal"])
    expect(wi[key], key).toEqual(pi[key]);
  let worst = 0;
  const within = (key: string, a: unknown, b: unknown, allowed: (i: number) => number) => {
    if (a === null || b === null) return expect(a, key).toEqual(b);
    const [x, y] = [flat(a), flat(b)];
    x.forEach((xi, i) => {
      const ratio = Math.abs(xi - y[i]!) / Math.max(allowed(i), Number.MIN_VALUE);
      worst = Math.max(worst, ratio);
    });
  };
  const tol = (pi.tolerance as number[] | null) ?? [0, 0, 0];
  for (const [i, key] of ["alpha", "u", "v"].entries()) within(key, wi[key], pi[key], () => tol[i]! / 16);
  const cols = [0, 1, 2].map((j) => norm((pi.matrix as number[][]).map((row) => row[j]!)));
  const cond = (pi.cond as number | null) ?? 1;
  const inv = flat(pi.inverse ?? [0]);
  within("det", wi.det, pi.det, () => 16 * EPS * cols[0]! * cols[1]! * cols[2]!);
  within("inverse", wi.inverse, pi.inverse, () => 16 * EPS * cond * maxAbs(inv));
  within("cond", wi.cond, pi.cond, () => 16 * EPS * cond * cond);
  within("tolerance", wi.tolerance, pi.tolerance, (i) => 16 * EPS * cond * tol[i]!);
  const { P, r, v1 } = scene;
  const [e12, e13] = [pi.e12 as number[], pi.e13 as number[]];
  const [a, u, v] = [pi.alpha as number, pi.u as number, pi.v as number];
  within(
    "point",
    wi.point,
    pi.point,
    (i) => (tol[0]! / 16) * Math.abs(r[i]!) + 4 * EPS * (Math.abs(P[i]!) + Math.abs(a * r[i]!)),
  );
  within(
    "point_uv",
    wi.point_uv,
    pi.point_uv,
    (i) =>
      (tol[1]! / 16) * Math.abs(e12[i]!) +
      (tol[2]! / 16) * Math.abs(e13[i]!) +
      4 * EPS * (Math.abs(v1[i]!) + Math.abs(u * e12[i]!) + Math.abs(v * e13[i]!)),
  );
  const [wc, pc] = [web.closest as Dict, py.closest as Dict];
  expect(wc.status).toBe(pc.status);
  expect(wc.region).toBe(pc.region);
  // r = n̂ is perpendicular to the plane, so closest's system is as well conditioned as the
  // triangle's shape allows: a first-order estimate relative to the scene's size.
  const size = Math.max(1, ...[scene.v1, scene.v2, scene.v3, scene.P].flat().map(Math.abs));
  for (const key of ["distance", "closest", "foot", "alpha"])
    within(key, wc[key], pc[key], () => 64 * EPS * cond * size);
  for (const key of ["u", "v"])
    within(key, wc[key], pc[key], () => 64 * EPS * cond * Math.max(1, Math.abs(pc[key] as number)));
  return worst;
}

test("1,000 random scenes: the worker (Pyodide) and CPython give the same to_dict()", async ({ page }) => {
  test.setTimeout(300_000);
  const scenes = randomScenes(1000);
  await openApp(page);
  // Python restored from the numpy snapshot (numpy and raytri imported before it was taken).
  await expect(page.getByTestId("engine")).toHaveAttribute("title", /memory snapshot with numpy and raytri inside/);
  // Through the app's worker, with the client's ask() (no redraw per scene).
  const web = await page.evaluate(async (scenes) => {
    const solver = (window as unknown as { __raytri: { solver: { ask(s: unknown): Promise<string> } } }).__raytri
      .solver;
    const answers: unknown[] = [];
    for (const scene of scenes) answers.push(JSON.parse(await solver.ask(scene)));
    return answers;
  }, scenes);
  const py = cpython(scenes);
  expect(web).toHaveLength(1000);
  const worst = scenes.map((scene, i) => compare(scene, web[i] as Answer, py[i]!));
  const statuses = new Set((py as Answer[]).map((a) => (a.ok ? (a.intersect as Dict).status : "error")));
  expect([...statuses].sort()).toEqual(["degenerate", "inside", "outside", "parallel"]);
  console.log(`browser vs CPython: worst difference = ${Math.max(...worst).toPrecision(3)} of the allowed`);
  expect(Math.max(...worst)).toBeLessThanOrEqual(1);
});
