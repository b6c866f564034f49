// dist/ on a static host set up as README's "Hosting it" says (scripts/serve-hosted.mjs: a
// sub-path, the precompressed files, the headers of public/_headers), and two real deployments
// one after the other: dist/ itself (the build npm test made, "a") and build "b"
// (scripts/build-version.mjs), which differs in every chunk and says its name in a <meta>.
// The service worker runs here (the other specs block it), so these tests are slow.
import { expect, test, type Page } from "./test";
import { spawnSync } from "node:child_process";
import { copyFileSync, existsSync, mkdirSync, statSync } from "node:fs";
import { expectPythonMatches, settledScene } from "./app";
import { serveHosted } from "../../scripts/serve-hosted.mjs";

const PREFIX = "/course/raytri-lab/";
const BUILDS = { a: "dist", b: ".builds/b" };
// One worker runs this file in order: two workers building "b" at once would trip Vite's lock.
test.describe.configure({ mode: "default" });
const SHOTS = ".builds/shots";

/** Builds "b" unless a build newer than dist/ is there (npm test builds dist/ first). */
function buildB(): void {
  const index = `${BUILDS.b}/index.html`;
  if (
    existsSync(index) &&
    existsSync("dist/index.html") &&
    statSync(index).mtimeMs > statSync("dist/index.html").mtimeMs
  )
    return;
  const result = spawnSync(process.execPath, ["scripts/build-version.mjs", "b", BUILDS.b], { stdio: "inherit" });
  expect(result.status).toBe(0);
}

test.beforeAll(() => {
  test.setTimeout(300_000);
  buildB();
});

let server: Awaited<ReturnType<typeof serveHosted>>;
test.beforeEach(async () => {
  server = await serveHosted({ root: BUILDS.a, prefix: PREFIX });
});
test.afterEach(async () => server.close());

/** "a" for dist/ (a plain build has no marker), else the marker's name. */
const buildOf = async (page: Page) =>
  (await page.locator('meta[name="raytri-build"]').count())
    ? await page.locator('meta[name="raytri-build"]').getAttribute("content")
    : "a";

async function open(page: Page, hash = ""): Promise<string[]> {
  const errors: string[] = [];
  page.on("pageerror", (err) => errors.push(String(err)));
  await page.goto(server.url + hash);
  await expect(page.getByTestId("engine")).toHaveAttribute("data-state", "ready", { timeout: 90_000 });
  return errors;
}

test("the host's headers: types, precompressed files, the policy and cache rules", async ({ page, request }) => {
  test.setTimeout(180_000);
  const get = (path: string) => request.get(server.url + path, { headers: { "Accept-Encoding": "br, gzip" } });
  const index = await get("");
  expect(index.headers()["cache-control"]).toBe("no-cache");
  expect(index.headers()["content-security-policy"]).toContain("script-src 'self' 'wasm-unsafe-eval'");
  const entry = /assets\/index-[^"]+\.js/.exec(await index.text())![0];
  const asset = await get(entry);
  expect(asset.headers()["cache-control"]).toBe("public, max-age=31536000, immutable");
  expect(asset.headers()["content-encoding"]).toBe("br");
  expect(asset.headers()["content-type"]).toMatch(/^text\/javascript/);
  const wasm = await get("pyodide/pyodide.asm.wasm");
  expect(wasm.headers()["content-type"]).toBe("application/wasm");
  expect(wasm.headers()["content-encoding"]).toBe("br");
  expect(wasm.headers()["cache-control"]).toBe("no-cache");
  for (const path of ["sw.js", "sw-keep.js", "pyodide/snapshot.bin"])
    expect((await get(path)).headers()["cache-control"], path).toBe("no-cache");

  const violations: string[] = [];
  page.on("console", (m) => /Content Security Policy|Refused to/i.test(m.text()) && violations.push(m.text()));
  const errors = await open(page, "#P=0.5,0.5,2&r=0,0,-1");
  await settledScene(page);
  expect(await buildOf(page)).toBe("a");
  expect(violations).toEqual([]);
  expect(errors).toEqual([]);
});

test("a first-visit tab across a deploy: the editor chunk is gone, it retries, then a reload keeps the edits", async ({
  page,
}) => {
  test.setTimeout(240_000);
  const errors = await open(page);
  // Edits saved earlier (as the Python tab saves them while typing).
  await page.evaluate(() => localStorage.setItem("raytri:python:intersect.py", "# kept across the deploy\n"));
  const editorRequests: number[] = [];
  page.on("response", (r) => /assets\/editor-/.test(r.url()) && editorRequests.push(r.status()));
  server.setRoot(BUILDS.b); // the deployment
  await page.getByTestId("tab-python").click();
  await expect(page.getByTestId("python-status")).toHaveAttribute("data-state", "error", { timeout: 30_000 });
  expect(editorRequests[0]).toBe(404);
  await page.getByTestId("python-reload").click();
  await expect(page.getByTestId("engine")).toHaveAttribute("data-state", "ready", { timeout: 90_000 });
  expect(await buildOf(page)).toBe("b");
  await page.getByTestId("tab-python").click();
  await expect(page.getByTestId("python-status")).toHaveAttribute("data-state", "shipped");
  await expect(page.getByTestId("python-status")).toContainText("saved edits to intersect.py are back");
  expect(errors).toEqual([]);
});

test.describe("with the service worker", () => {
  test.use({ serviceWorkers: "allow" });

  test("offline after one visit, under the sub-path with the host's headers", async ({ page, context }) => {
    test.setTimeout(240_000);
    const errors = await open(page);
    await expect(page.locator("html")).toHaveAttribute("data-offline", "ready", { timeout: 150_000 });
    await context.setOffline(true);
    await page.reload();
    await expect(page.getByTestId("engine")).toHaveAttribute("data-state", "ready", { timeout: 90_000 });
    await page.getByTestId("handle-P").focus();
    await page.keyboard.press("ArrowLeft");
    await expectPythonMatches(page);
    expect(errors).toEqual([]);
  });

  test("an update: Reload in one tab shows the new build there; the other tab keeps working on the old one", async ({
    context,
  }, testInfo) => {
    test.setTimeout(420_000);
    const one = await context.newPage();
    const errorsOne = await open(one);
    await expect(one.locator("html")).toHaveAttribute("data-offline", "ready", { timeout: 150_000 });
    const two = await context.newPage();
    await two.setViewportSize({ width: 390, height: 844 });
    const errorsTwo = await open(two, "#P=0.3,0.2,1.5&r=0,0,-1");
    await two.evaluate(() => Object.assign(window, { __sameDocument: true }));

    server.setRoot(BUILDS.b); // the deployment; the first tab checks for an update
    await one.evaluate(async () => (await navigator.serviceWorker.getRegistration())?.update());
    for (const page of [one, two]) await expect(page.getByTestId("update-reload")).toBeVisible({ timeout: 120_000 });
    mkdirSync(SHOTS, { recursive: true });
    for (const [page, name] of [
      [one, "update-bar-1280x800.png"],
      [two, "update-bar-390x844.png"],
    ] as const) {
      await page.screenshot({ path: testInfo.outputPath(name) });
      copyFileSync(testInfo.outputPath(name), `${SHOTS}/${name}`);
    }

    await one.getByTestId("update-reload").click();
    await expect.poll(() => buildOf(one), { timeout: 60_000 }).toBe("b");
    await expect(one.getByTestId("engine")).toHaveAttribute("data-state", "ready", { timeout: 90_000 });

    // The other tab did not reload: same document, old build, and it says why.
    await expect(two.locator("#update")).toHaveAttribute("data-state", "elsewhere", { timeout: 30_000 });
    await two.screenshot({ path: testInfo.outputPath("update-elsewhere-390x844.png") });
    copyFileSync(testInfo.outputPath("update-elsewhere-390x844.png"), `${SHOTS}/update-elsewhere-390x844.png`);
    expect(await two.evaluate(() => (window as unknown as { __sameDocument?: boolean }).__sameDocument)).toBe(true);
    expect(await buildOf(two)).toBe("a");
    // Its lazily loaded editor is build a's chunk, which the host no longer has: the service
    // worker kept it for this tab.
    await two.getByTestId("tab-python").click();
    await expect(two.getByTestId("python-status")).toHaveAttribute("data-state", "shipped", { timeout: 30_000 });
    await two.getByTestId("handle-P").focus();
    await two.keyboard.press("ArrowLeft");
    await expectPythonMatches(two);
    // An edit typed there survives that tab's own reload into the new build.
    await two.locator(".cm-content").click();
    await two.keyboard.press("Control+End");
    await two.keyboard.type("\n# typed on the old build");
    await two.getByTestId("update-reload").click();
    await expect.poll(() => buildOf(two), { timeout: 60_000 }).toBe("b");
    await expect(two.getByTestId("engine")).toHaveAttribute("data-state", "ready", { timeout: 90_000 });
    await two.getByTestId("tab-python").click();
    await expect(two.getByTestId("python-status")).toContainText("saved edits to intersect.py are back");
    expect(two.url()).toContain("P=0.2,0.2,1.5"); // the scene as moved on the old build
    // No tab runs build a any more: its kept files go.
    await expect
      .poll(
        () =>
          one.evaluate(async () => {
            navigator.serviceWorker.controller?.postMessage({ type: "raytri:prune" });
            await new Promise((done) => setTimeout(done, 200));
            return (await caches.keys()).filter((n) => n.startsWith("raytri-previous-"));
          }),
        { timeout: 30_000 },
      )
      .toEqual([]);
    expect([...errorsOne, ...errorsTwo]).toEqual([]);
  });
});
