// How Python starts (web/src/solver/snapshot-restore.ts): from the numpy snapshot (numpy and
// raytri inside, scripts/make-snapshot.mjs), else the plain snapshot, else a normal start. Each
// refusal is logged once, named in the engine's tooltip, and the page still answers as Python does.
import { readFileSync } from "node:fs";
import { expect, test, type Page } from "./test";
import { expectPythonMatches, openApp, pageErrors, settledScene } from "./app";

test.afterEach(({ page }) => expect(pageErrors(page)).toEqual([]));

const NUMPY_META = "**/pyodide/numpy-snapshot.json";
const NUMPY_IMAGE = "**/pyodide/numpy-snapshot.bin";
const PLAIN = "**/pyodide/snapshot.bin";
const WHEEL = /numpy-.*\.whl$/;

interface Start {
  path: string;
  refused: string[];
  summary: string;
}
const startInfo = (page: Page): Promise<Start> =>
  page.workers()[0]!.evaluate(() => (self as unknown as { __raytriStart: Start }).__raytriStart);
const fromSnapshot = (page: Page) =>
  page.evaluate(
    () =>
      (window as unknown as { __raytri: { store: { engine: { value: { fromSnapshot?: boolean } } } } }).__raytri.store
        .engine.value.fromSnapshot,
  );

/** Console warnings of the page and its worker. */
function warnings(page: Page): string[] {
  const seen: string[] = [];
  page.on("console", (m) => m.type() === "warning" && seen.push(m.text()));
  return seen;
}

const json = async (page: Page, url: string) =>
  JSON.parse((await (await page.request.get(url)).body()).toString("utf8")) as Record<string, unknown>;

/** Serves numpy-snapshot.json changed by `edit`. */
async function editMeta(page: Page, edit: (meta: Record<string, unknown>) => void): Promise<void> {
  const meta = await json(page, "./pyodide/numpy-snapshot.json");
  edit(meta);
  await page.route(NUMPY_META, (route) => route.fulfill({ status: 200, json: meta }));
}

async function answersCorrectly(page: Page): Promise<void> {
  await settledScene(page);
  await page.getByTestId("input-P-x").fill("0.8");
  await page.getByTestId("input-P-x").press("Enter");
  await expectPythonMatches(page);
}

test("Python starts from the numpy snapshot: no wheel downloaded, answers as Python does", async ({ page }) => {
  const seen = warnings(page);
  const wheels: string[] = [];
  page.on("request", (r) => WHEEL.test(r.url()) && wheels.push(r.url()));
  await openApp(page);
  expect(await startInfo(page)).toMatchObject({ path: "numpy snapshot", refused: [] });
  expect(await fromSnapshot(page)).toBe(true);
  await expect(page.getByTestId("engine")).toHaveAttribute("title", /memory snapshot with numpy and raytri inside/);
  await answersCorrectly(page);
  expect(wheels).toEqual([]);
  expect(seen.filter((w) => /snapshot/.test(w))).toEqual([]);
});

test("after a restore, an edited solver that imports more of numpy runs: the files unpack on demand", async ({
  page,
}) => {
  const wheels: string[] = [];
  page.on("request", (r) => WHEEL.test(r.url()) && wheels.push(r.url()));
  await openApp(page);
  const scene = await settledScene(page);
  expect(wheels).toEqual([]); // nothing unpacked before "ready"
  const web = readFileSync("py/raytri/web.py", "utf8");
  // numpy.ctypeslib is not imported in the snapshot, and no numpy file is in its memory. (A small
  // one: the first compile after a restore is slow on a busy machine and the client's watchdog is 5 s.)
  const edited =
    `${web}\nimport ctypes\nimport numpy.ctypeslib\n\n` +
    "assert numpy.ctypeslib.as_array((ctypes.c_double * 2)(1, 2)).tolist() == [1.0, 2.0]\n";
  const load = (text: string) =>
    page.evaluate(
      ([files, scene]) =>
        (
          window as unknown as { __raytri: { solver: { loadSolver(f: unknown, s: unknown): Promise<unknown> } } }
        ).__raytri.solver.loadSolver(files, scene),
      [{ "web.py": text }, scene] as const,
    );
  // The first compile after a restore also compiles CPython's compiler (V8 compiles wasm lazily):
  // an unchanged file first, so a busy machine stays inside the client's 5 s watchdog.
  expect(await load(web)).toEqual({ ok: true });
  expect(wheels).toEqual([]);
  expect(await load(edited)).toEqual({ ok: true });
  expect(wheels).toHaveLength(1);
  await answersCorrectly(page);
});

// Each way the numpy snapshot can be wrong: the plain snapshot answers instead.
const numpyCases: [string, RegExp, (page: Page) => Promise<unknown>][] = [
  ["missing", /numpy-snapshot\.json: HTTP 404/, (page) => page.route(NUMPY_META, (r) => r.fulfill({ status: 404 }))],
  [
    "damaged",
    /./,
    async (page) => {
      // The right size, so it is Pyodide that refuses it.
      const { snapshotBytes } = await json(page, "./pyodide/numpy-snapshot.json");
      const junk = Buffer.alloc(snapshotBytes as number, 7);
      await page.route(NUMPY_IMAGE, (r) => r.fulfill({ status: 200, body: junk }));
    },
  ],
  [
    "made by another runtime build",
    /another runtime build/,
    (page) => editMeta(page, (m) => (m.buildId = "0".repeat(64))),
  ],
  [
    "made with another numpy wheel",
    /another numpy wheel/,
    (page) => editMeta(page, (m) => ((m.wheel as { sha256: string }).sha256 = "0".repeat(64))),
  ],
  [
    "holding other solver files than the build's",
    /other solver files/,
    async (page) => {
      // As if py/raytri changed after the snapshot was made: the build serves a newer package.
      await page.route("**/assets/__init__-*.py", async (route) => {
        const text = (await (await route.fetch()).text()).replace(
          /__version__ = "([^"]+)"/,
          '__version__ = "$1+newer"',
        );
        await route.fulfill({ status: 200, contentType: "text/x-python", body: text });
      });
    },
  ],
  [
    "with numpy's side modules placed differently",
    /landed elsewhere/,
    (page) =>
      editMeta(page, (m) => {
        const layout = m.layout as [string, number, number][];
        layout[1]![1] += 16;
      }),
  ],
];

for (const [what, reason, arrange] of numpyCases) {
  test(`a numpy snapshot ${what}: the plain snapshot starts Python, said once, and it answers`, async ({ page }) => {
    test.setTimeout(150_000); // two starts, one after the other
    const seen = warnings(page);
    await arrange(page);
    await openApp(page);
    const start = await startInfo(page);
    expect(start.path).toBe("plain snapshot");
    expect(start.refused).toHaveLength(1);
    expect(start.refused[0]).toMatch(reason);
    expect(await fromSnapshot(page)).toBe(true);
    await expect(page.getByTestId("engine")).toHaveAttribute("title", /numpy loaded after it \(numpy snapshot: /);
    expect(seen.filter((w) => /numpy snapshot did not restore/.test(w))).toHaveLength(1);
    await answersCorrectly(page);
    if (what.startsWith("holding other solver files")) {
      // The newer files answer, not the snapshot's raytri.
      const versions = await page.evaluate(
        () =>
          (window as unknown as { __raytri: { store: { engine: { value: { versions: Record<string, string> } } } } })
            .__raytri.store.engine.value.versions,
      );
      expect(versions.raytri).toMatch(/\+newer$/);
    }
  });
}

// The plain snapshot wrong as well: Python starts the normal way.
const plainCases: [string, ((page: Page) => Promise<Buffer>) | null][] = [
  ["missing", null],
  ["damaged", async () => Buffer.alloc(64 * 1024, 7)],
  [
    "made by another runtime build",
    async (page: Page) => {
      // A real snapshot with its build id (bytes 16–47 of the header) changed.
      const bytes = Buffer.from(await (await page.request.get("./pyodide/snapshot.bin")).body());
      for (let i = 16; i < 48; i++) bytes[i] = bytes[i]! ^ 0xff;
      return bytes;
    },
  ],
];

for (const [what, body] of plainCases) {
  test(`no numpy snapshot and a plain snapshot that is ${what}: Python starts the normal way and answers`, async ({
    page,
  }) => {
    test.setTimeout(150_000); // three starts, one after the other
    const seen = warnings(page);
    const replacement = body ? await body(page) : null;
    await page.route(NUMPY_META, (route) => route.fulfill({ status: 404 }));
    await page.route(PLAIN, (route) =>
      replacement ? route.fulfill({ status: 200, body: replacement }) : route.fulfill({ status: 404, body: "" }),
    );
    await openApp(page);
    expect((await startInfo(page)).path).toBe("normal start");
    expect(await fromSnapshot(page)).toBe(false);
    await expect(page.getByTestId("engine")).toHaveAttribute(
      "title",
      /started without a memory snapshot \(numpy snapshot: .*; plain snapshot: /,
    );
    expect(seen.filter((w) => /start-up snapshot did not restore/.test(w))).toHaveLength(1);
    await answersCorrectly(page);
  });
}

test("on the plain path, numpy's wheel downloads while the runtime does: no fetch waits for Python", async ({
  page,
}) => {
  await page.route(NUMPY_META, (route) => route.fulfill({ status: 404 }));
  let wheelAsked = false;
  let wheelAskedWhileWasmHeld = false;
  page.on("request", (r) => {
    if (WHEEL.test(r.url())) wheelAsked = true;
  });
  // Hold the runtime's wasm back: Python cannot start until it arrives.
  await page.route("**/pyodide/pyodide.asm.wasm", async (route) => {
    for (let i = 0; i < 100 && !wheelAsked; i++) await new Promise((r) => setTimeout(r, 50));
    wheelAskedWhileWasmHeld = wheelAsked;
    await route.continue();
  });
  await openApp(page);
  expect(wheelAskedWhileWasmHeld).toBe(true);
  await answersCorrectly(page);
});

test("the numpy snapshot's side modules download while the image does", async ({ page }) => {
  const count = ((await json(page, "./pyodide/numpy-snapshot.json")).sideModules as unknown[]).length;
  let imageDone = false;
  const sideModulesBeforeImage: string[] = [];
  page.on("request", (r) => {
    if (/numpy-so\/.*\.wasm$/.test(r.url()) && !imageDone) sideModulesBeforeImage.push(r.url());
  });
  await page.route(NUMPY_IMAGE, async (route) => {
    const response = await route.fetch();
    for (let i = 0; i < 100 && sideModulesBeforeImage.length < count; i++) await new Promise((r) => setTimeout(r, 50));
    imageDone = true;
    await route.fulfill({ response });
  });
  await openApp(page);
  expect(sideModulesBeforeImage).toHaveLength(count);
  expect((await startInfo(page)).path).toBe("numpy snapshot");
});
