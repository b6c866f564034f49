// Solid mode (mode=solid): a ray through a mesh, every crossing from raytri.mesh_web in α order
// with the parity verdict; the user's own STL by picker and by drop; a bad file; voxels; the
// shared edge counted twice by the naive inclusive test.
import { expect, test, type Page } from "./test";
import { openApp, pageErrors } from "./app";
import { sphereStl } from "../../scripts/sphere-stl.mjs";

test.afterEach(({ page }) => expect(pageErrors(page)).toEqual([]));

/** A closed tetrahedron (0,0,0) (4,0,0) (0,4,0) (0,0,4) as ASCII STL, outward normals. */
function tetraStl(name = "tetra"): string {
  const v = [
    [0, 0, 0],
    [4, 0, 0],
    [0, 4, 0],
    [0, 0, 4],
  ];
  const faces = [
    [0, 2, 1],
    [0, 1, 3],
    [0, 3, 2],
    [1, 2, 3],
  ];
  const facets = faces
    .map(
      (f) =>
        `facet normal 0 0 0\n  outer loop\n${f.map((i) => `    vertex ${v[i]!.join(" ")}\n`).join("")}  endloop\nendfacet\n`,
    )
    .join("");
  return `solid ${name}\n${facets}endsolid ${name}\n`;
}

type Hooks = {
  __raytri: {
    store: { solid: { value: { mesh: { name: string; indices: Uint32Array } | null; voxels: unknown } } };
    view: {
      voxelCount(): number;
      voxelTriangles(): number;
      solidDrawnFaces(): number;
      quality: { software: boolean };
    };
  };
};

const meshFaces = (page: Page) =>
  page.evaluate(() => {
    const mesh = (window as unknown as Hooks).__raytri.store.solid.value.mesh;
    return mesh ? { name: mesh.name, faces: mesh.indices.length / 3 } : null;
  });

const parity = (page: Page) => page.getByTestId("solid-parity");

test("solid mode from a link: the crossings panel, its count and parity as Python says", async ({ page }) => {
  await openApp(page, "#P=1,1,1&r=0.1,0.2,1&mode=solid&mesh=cube");
  const panel = page.getByTestId("solid");
  await expect(panel).toBeVisible();
  await expect(page.getByTestId("mode-solid")).toHaveAttribute("aria-pressed", "true");
  // P inside the cube [0, 2]³: one crossing ahead (odd), one behind.
  await expect(parity(page)).toHaveText("P is inside: 1 crossing ahead (odd)");
  await expect(parity(page)).toHaveAttribute("data-python", "true");
  const rows = page.getByTestId("solid-crossings").locator("tbody tr");
  await expect(rows).toHaveCount(2);
  await expect(rows.nth(0)).toContainText("in (behind P)");
  await expect(rows.nth(1)).toContainText("out");
  // A row shows its triangle's own system.
  await rows.nth(1).click();
  await expect(page.getByTestId("solid-triangle")).toContainText("triangle 46");
  await expect(page.getByTestId("solid-triangle")).toContainText("v1 = ");
  // P outside: even.
  await page.evaluate(() =>
    (
      window as unknown as { __raytri: { actions: { setHandle(n: string, v: number[]): void } } }
    ).__raytri.actions.setHandle("P", [1, 1, -1]),
  );
  await expect(parity(page)).toHaveText("P is outside: 2 crossings ahead (even)");
  expect(await meshFaces(page)).toEqual({ name: "cube", faces: 48 });
});

test("the mesh switch loads the bunny; mesh=bunny is in the link", async ({ page }) => {
  await openApp(page, "#P=0,0.1,0&r=0,1,0&mode=solid");
  await expect(parity(page)).toContainText("P is");
  await page.getByTestId("solid-mesh").selectOption("bunny");
  await expect.poll(() => meshFaces(page), { timeout: 60_000 }).toMatchObject({ name: "bunny" });
  await expect(page).toHaveURL(/mesh=bunny/);
  await expect(parity(page)).toContainText(/crossings? ahead/);
});

test("your own STL by the file picker and by drop; a bad file is refused and the mesh stays", async ({ page }) => {
  await openApp(page, "#P=0.5,0.5,0.5&r=0.1,0.2,1&mode=solid");
  await expect(parity(page)).toContainText("P is inside");
  await page.getByTestId("solid-file").setInputFiles({
    name: "tetra.stl",
    mimeType: "model/stl",
    buffer: Buffer.from(tetraStl()),
  });
  await expect.poll(() => meshFaces(page)).toEqual({ name: "file", faces: 4 });
  await expect(page).toHaveURL(/mesh=file/);
  await expect(page.getByTestId("solid-own")).toContainText("cannot be in a link");
  await expect(parity(page)).toHaveText("P is inside: 1 crossing ahead (odd)");

  // A bad file: Python's ValueError is named, the tetrahedron stays.
  await page.getByTestId("solid-file").setInputFiles({
    name: "broken.stl",
    mimeType: "model/stl",
    buffer: Buffer.from("solid x\nfacet normal 0 0 1\n outer loop\n vertex 0 0\n"),
  });
  await expect(page.getByTestId("solid-error")).toContainText("“broken.stl” could not be read");
  await expect(page.getByTestId("solid-error")).toContainText("The mesh on screen stays");
  expect(await meshFaces(page)).toEqual({ name: "file", faces: 4 });

  // Back to the cube, then drop the file on the view.
  await page.getByTestId("solid-mesh").selectOption("cube");
  await expect.poll(() => meshFaces(page)).toEqual({ name: "cube", faces: 48 });
  const text = tetraStl("dropped");
  const transfer = await page.evaluateHandle((stl) => {
    const data = new DataTransfer();
    data.items.add(new File([stl], "dropped.stl", { type: "model/stl" }));
    return data;
  }, text);
  await page.locator("#stage").dispatchEvent("dragover", { dataTransfer: transfer });
  await page.locator("#stage").dispatchEvent("drop", { dataTransfer: transfer });
  await expect.poll(() => meshFaces(page)).toEqual({ name: "file", faces: 4 });
  await expect(page.getByTestId("solid-status")).toContainText("dropped.stl");
});

test("a mesh bigger than a software renderer draws at speed is drawn from a simplified copy, and all of it counts", async ({
  page,
}) => {
  test.setTimeout(180_000); // two 60,000-face meshes read, simplified and drawn
  await openApp(page, "#P=0,0,0.1&r=0.1,0.2,1&mode=solid&mesh=cube");
  // Headless Chromium draws with SwiftShader: 50,000 faces at most.
  expect(await page.evaluate(() => (window as unknown as Hooks).__raytri.view.quality.software)).toBe(true);
  await page
    .getByTestId("solid-file")
    .setInputFiles({ name: "sphere.stl", mimeType: "model/stl", buffer: sphereStl(101, 300) });
  await expect.poll(() => meshFaces(page), { timeout: 60_000 }).toEqual({ name: "file", faces: 60_000 });
  const note = page.getByTestId("solid-drawn");
  await expect(note).toHaveAttribute("data-final", "true", { timeout: 60_000 });
  await expect(note).toBeVisible();
  await expect(note).toHaveText(/^Drawn from [\d,]+ of 60,000 triangles, to keep the view quick; every crossing/);
  const drawn = Number(await note.getAttribute("data-faces"));
  expect(drawn).toBeGreaterThan(10_000);
  expect(drawn).toBeLessThanOrEqual(50_000);
  expect(await page.evaluate(() => (window as unknown as Hooks).__raytri.view.solidDrawnFaces())).toBe(drawn);
  // Python counts with every face: from the centre, one crossing ahead.
  await expect(parity(page)).toHaveText("P is inside: 1 crossing ahead (odd)");
  // A small mesh is drawn whole, and the note goes.
  await page.getByTestId("solid-mesh").selectOption("cube");
  await expect.poll(() => meshFaces(page)).toEqual({ name: "cube", faces: 48 });
  await expect(note).toBeHidden();
  expect(await page.evaluate(() => (window as unknown as Hooks).__raytri.view.solidDrawnFaces())).toBe(48);
  // Out of solid mode the note never shows.
  await page
    .getByTestId("solid-file")
    .setInputFiles({ name: "sphere.stl", mimeType: "model/stl", buffer: sphereStl(101, 300) });
  await expect(note).toHaveAttribute("data-final", "true", { timeout: 60_000 });
  await page.getByTestId("mode-ray").click();
  await expect(note).toBeHidden();
});

test("voxelize: cells drawn and Python's time shown", async ({ page }) => {
  await openApp(page, "#mode=solid&mesh=torus");
  await expect.poll(() => meshFaces(page)).toMatchObject({ name: "torus" });
  await page.getByText("Voxelize", { exact: true }).first().click(); // opens the details
  await page.getByTestId("voxel-n").fill("24");
  await page.getByTestId("voxelize").click();
  await expect(page.getByTestId("voxel-status")).toContainText(/24³ grid: [\d,]+ cells inside; Python took [\d.]+ ms/, {
    timeout: 60_000,
  });
  // The squares are built in a worker and drawn when they arrive.
  const count = () => page.evaluate(() => (window as unknown as Hooks).__raytri.view.voxelCount());
  await expect.poll(count).toBeGreaterThan(0);
  const status = await page.getByTestId("voxel-status").textContent();
  expect(status).toContain(`${(await count()).toLocaleString("en-US")} cells inside`);
  expect(Number(await page.getByTestId("voxel-status").getAttribute("data-ms"))).toBeGreaterThan(0);
});

test("the voxel grid sliced by its slider: fewer cells drawn, and all again at the top", async ({ page }) => {
  await openApp(page, "#mode=solid&mesh=cube");
  await expect.poll(() => meshFaces(page)).toMatchObject({ name: "cube" });
  await page.getByText("Voxelize", { exact: true }).first().click();
  await page.getByTestId("voxel-n").fill("16");
  await page.getByTestId("voxelize").click();
  await expect(page.getByTestId("voxel-status")).toContainText("16³ grid", { timeout: 60_000 });
  const drawn = () => page.evaluate(() => (window as unknown as Hooks).__raytri.view.voxelCount());
  // The cube fills its own box: every one of the 16³ cells.
  await expect.poll(drawn).toBe(4096);
  const slider = page.getByTestId("voxel-slice");
  await slider.focus();
  for (let i = 0; i < 12; i++) await page.keyboard.press("ArrowLeft");
  await expect(slider).toHaveValue("4");
  await expect(page.getByText("cut below z layer 4 of 16")).toBeVisible();
  await expect.poll(drawn).toBe(4 * 256);
  await page.keyboard.press("End");
  await expect.poll(drawn).toBe(4096);
});

test("on a software rasteriser a grid of more than 8,000 cells is drawn as its shell", async ({ page }) => {
  await openApp(page, "#mode=solid&mesh=cube");
  await expect.poll(() => meshFaces(page)).toMatchObject({ name: "cube" });
  expect(await page.evaluate(() => (window as unknown as Hooks).__raytri.view.quality.software)).toBe(true);
  await page.getByText("Voxelize", { exact: true }).first().click();
  await page.getByTestId("voxel-n").fill("32");
  await page.getByTestId("voxelize").click();
  // Every cell of the cube's own box is inside; only those with a face outside are drawn.
  await expect(page.getByTestId("voxel-status")).toContainText("32,768 cells inside", { timeout: 60_000 });
  const drawn = () => page.evaluate(() => (window as unknown as Hooks).__raytri.view.voxelCount());
  const triangles = () => page.evaluate(() => (window as unknown as Hooks).__raytri.view.voxelTriangles());
  await expect.poll(drawn).toBe(32 ** 3 - 30 ** 3);
  // Face by face: the 6 · 32² outer faces, 2 triangles each (as boxes: 12 for each of 5,768).
  expect(await triangles()).toBe(2 * 6 * 32 ** 2);
  // Cut below layer 16: the shell below it, and the cut's 32² tops (30² of them inner cells).
  const slider = page.getByTestId("voxel-slice");
  await slider.focus();
  for (let i = 0; i < 16; i++) await page.keyboard.press("ArrowLeft");
  await expect(slider).toHaveValue("16");
  await expect.poll(drawn).toBe(32 ** 2 + 15 * (32 ** 2 - 30 ** 2) + 30 ** 2);
  expect(await triangles()).toBe(2 * (32 ** 2 + 16 * 4 * 32 + 32 ** 2));
});

test("voxelizing runs in slabs: progress shows, Cancel stops it and keeps the grid before", async ({ page }) => {
  await openApp(page, "#mode=solid&mesh=cube");
  // A mesh big enough that a 256³ grid takes seconds on any machine (the bunny's takes about one).
  const faces = 2 * 200 * 400;
  await page
    .getByTestId("solid-file")
    .setInputFiles({ name: "sphere.stl", mimeType: "model/stl", buffer: sphereStl(201, 400) });
  await expect.poll(() => meshFaces(page), { timeout: 60_000 }).toMatchObject({ name: "file", faces });
  await page.getByText("Voxelize", { exact: true }).first().click();
  await page.getByTestId("voxel-n").fill("16");
  await page.getByTestId("voxelize").click();
  await expect(page.getByTestId("voxel-status")).toContainText("16³ grid", { timeout: 60_000 });
  const before = await page.getByTestId("voxel-status").textContent();
  await page.getByTestId("voxel-n").fill("256");
  await page.getByTestId("voxelize").click();
  await expect(page.getByTestId("voxel-progress")).toBeVisible();
  await expect(page.getByTestId("voxel-status")).toContainText(/voxelizing… \(256³ cells, [1-9]\d? %\)/, {
    timeout: 60_000,
  });
  // Python answers the ray between slabs: a drag of P is not held up by the grid.
  const moved = await page.evaluate(() => {
    const hook = (window as unknown as { __raytri: { actions: { setScene(p: object): void } } }).__raytri;
    hook.actions.setScene({ P: [0.01, 0.12, 0.02] });
    return true;
  });
  expect(moved).toBe(true);
  await expect
    .poll(() =>
      page.evaluate(
        () =>
          (window as unknown as { __raytri: { store: { solid: { value: { crossings: { P: number[] } | null } } } } })
            .__raytri.store.solid.value.crossings?.P,
      ),
    )
    .toEqual([0.01, 0.12, 0.02]);
  await expect(page.getByTestId("voxel-status")).toContainText("voxelizing…");
  await page.getByTestId("voxel-cancel").click();
  await expect(page.getByTestId("voxel-status")).toContainText("Cancelled.", { timeout: 30_000 });
  await expect(page.getByTestId("voxel-status")).toContainText(before!.trim());
  await expect(page.getByTestId("voxel-progress")).toBeHidden();
  expect(await page.evaluate(() => (window as unknown as Hooks).__raytri.view.voxelCount())).toBeGreaterThan(0);
});

test("the distance from P to the solid, signed by inside or outside", async ({ page }) => {
  await openApp(page, "#mode=solid&mesh=cube&P=1,1,1.5&r=0,0,1");
  const nearest = page.getByTestId("solid-closest");
  await expect(nearest).toHaveText(
    /^Distance from P to the surface: 0\.5 \(nearest point inside a face of triangle \d+\); P is inside: signed distance −0\.5\.$/,
  );
  await expect(nearest).toHaveAttribute("data-signed", "-0.5");
  await page.evaluate(() =>
    (window as unknown as { __raytri: { actions: { setScene(p: object): void } } }).__raytri.actions.setScene({
      P: [3, 3, 3],
    }),
  );
  await expect(nearest).toContainText("at a vertex");
  await expect(nearest).toHaveAttribute("data-signed", /^1\.73205/);
});

test("a ray through a shared edge: the naive inclusive test counts it twice", async ({ page }) => {
  await openApp(page, "#mode=solid");
  await page.getByText("A ray through a shared edge").click();
  await page.getByTestId("solid-edge-case").click();
  await expect(parity(page)).toHaveText("P is inside: 1 crossing ahead (odd)");
  await expect(page.getByTestId("solid-crossings").locator("tbody tr")).toHaveCount(4);
  await page.getByTestId("solid-naive").check();
  await expect(parity(page)).toHaveText("P is outside: 2 crossings ahead (even) — wrong!");
  await expect(page.getByTestId("solid-rule")).toContainText("exactly one of its triangles");
  await page.getByTestId("solid-naive").uncheck();
  await expect(parity(page)).toHaveAttribute("data-count", "1");
});

for (const [width, height] of [
  [1280, 800],
  [390, 844],
] as const) {
  test(`screenshot of solid mode at ${width}×${height}`, async ({ page }) => {
    await page.setViewportSize({ width, height });
    await openApp(page, "#P=1,1,1&r=0.1,0.2,1&mode=solid");
    await expect(parity(page)).toContainText("P is inside");
    await page.waitForTimeout(500);
    await page.screenshot({ path: `test-results/solid-${width}x${height}.png`, fullPage: width < 500 });
  });
}
