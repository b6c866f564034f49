// Sharing: "Copy link" round trip, "Copy as Python" run under CPython gives the page's α, u, v,
// "Save image" downloads a PNG of the view with the numbers.
import { execFileSync } from "node:child_process";
import { existsSync, readFileSync } from "node:fs";
import { expect, test } from "./test";
import { currentScene, hashOf, numbers, openApp, pageErrors, settledScene } from "./app";

test.afterEach(({ page }) => expect(pageErrors(page)).toEqual([]));
test.use({ permissions: ["clipboard-read", "clipboard-write"] });

const clipboard = (page: import("./test").Page) => page.evaluate(() => navigator.clipboard.readText());
const SCENE = { v1: [1, -0.5, 0.25], v2: [3, 0.5, 0], v3: [0.5, 2.5, 0.75], P: [1.2, 0.7, 2.5], r: [0.05, 0.2, -1] };

test("Copy link gives a link that reopens the same scene, mode and step", async ({ page }) => {
  await openApp(page, hashOf(SCENE as never) + "&mode=distance&step=12"); // a distance step: a step brings its own mode
  await page.getByTestId("handle-P").focus();
  await page.keyboard.press("ArrowRight"); // a change made on the page, not in the link
  const scene = await settledScene(page);
  await page.getByTestId("copy-link").click();
  await expect(page.getByTestId("share-status")).toHaveText("Link copied.");
  const link = await clipboard(page);
  expect(link).toMatch(/^http:\/\/127\.0\.0\.1:\d+\/#v1=/);
  expect(link).toContain("mode=distance");
  expect(link).toContain("step=12");

  const other = await page.context().newPage(); // a fresh page of the same context: the hooks are on
  await other.goto(link);
  await expect(other.getByTestId("engine")).toHaveAttribute("data-state", "ready", { timeout: 60_000 });
  expect(await currentScene(other)).toEqual(scene);
  const settings = await other.evaluate(
    () =>
      (window as unknown as { __raytri: { store: { settings: { value: { mode: string; step: number } } } } }).__raytri
        .store.settings.value,
  );
  expect(settings).toMatchObject({ mode: "distance", step: 11 });
  await other.close();
});

test("Copy as Python: the snippet, run by CPython with numpy, prints the page's α, u, v", async ({ page }) => {
  const python = existsSync(".venv/bin/python") ? ".venv/bin/python" : "python3";
  await openApp(page, hashOf(SCENE as never));
  await settledScene(page);
  const shown = await numbers(page);
  await page.getByTestId("copy-python").click();
  await expect(page.getByTestId("share-status")).toContainText("Python copied");
  const code = await clipboard(page);
  expect(code).toContain("np.linalg.inv");
  const out = execFileSync(python, ["-c", code], { encoding: "utf8" });
  const read = (name: string) => Number(new RegExp(`^${name} = (\\S+)$`, "m").exec(out)?.[1]);
  expect(Math.abs(read("alpha") - shown.alpha)).toBeLessThan(1e-12 * Math.max(1, Math.abs(shown.alpha)));
  expect(Math.abs(read("u") - shown.u)).toBeLessThan(1e-12);
  expect(Math.abs(read("v") - shown.v)).toBeLessThan(1e-12);
  const verdict = await page.getByTestId("verdict").getAttribute("data-value");
  expect(out).toMatch(new RegExp(`^${verdict} `, "m"));
});

test("Copy as Python: a degenerate triangle, a parallel ray and a far miss print the page's verdict", async ({
  page,
}) => {
  const python = existsSync(".venv/bin/python") ? ".venv/bin/python" : "python3";
  const scenes = [
    { v1: [0, 0, 0], v2: [2, 0, 0], v3: [4, 0, 0], P: [0.5, 0.5, 1], r: [0, 0, -1] },
    { v1: [0, 0, 0], v2: [2, 0, 0], v3: [0, 2, 0], P: [0.5, 0.5, 1], r: [1, 0, 0] },
    { v1: [0, 0, 0], v2: [1, 0, 0], v3: [0, 1, 0], P: [-3, -3, 1e17], r: [0, 0, -1] },
  ];
  for (const scene of scenes) {
    await openApp(page, hashOf(scene as never));
    await settledScene(page);
    await page.getByTestId("copy-python").click();
    await expect(page.getByTestId("share-status")).toContainText("Python copied");
    const out = execFileSync(python, ["-c", await clipboard(page)], { encoding: "utf8" });
    const verdict = await page.getByTestId("verdict").getAttribute("data-value");
    expect(out.trim().split("\n").at(-1)!.split(/[ :]/)[0]).toBe(verdict);
  }
});

test("Save image downloads a PNG of the view with the numbers under it", async ({ page }) => {
  await openApp(page);
  await settledScene(page);
  const [download] = await Promise.all([page.waitForEvent("download"), page.getByTestId("save-image").click()]);
  expect(download.suggestedFilename()).toBe("raytri-lab.png");
  const png = readFileSync(await download.path());
  expect(png.subarray(1, 4).toString()).toBe("PNG");
  const width = png.readUInt32BE(16);
  const height = png.readUInt32BE(20);
  // At the view's drawing-buffer resolution (twice the CSS size on a software renderer).
  const buffer = await page
    .getByTestId("view")
    .locator("canvas")
    .evaluate((c: HTMLCanvasElement) => c.width);
  const view = await page.getByTestId("view").boundingBox();
  expect(width).toBe(buffer);
  expect(width).toBeGreaterThanOrEqual(Math.round(view!.width));
  expect(height).toBeGreaterThan((width / view!.width) * view!.height); // the caption strip below the picture
  // The picture is not blank: decode it in the page and count the distinct colours.
  const colours = await page.evaluate(async (b64) => {
    const img = new Image();
    img.src = `data:image/png;base64,${b64}`;
    await img.decode();
    const c = document.createElement("canvas");
    [c.width, c.height] = [img.width, img.height];
    const ctx = c.getContext("2d")!;
    ctx.drawImage(img, 0, 0);
    const data = ctx.getImageData(0, 0, c.width, c.height).data;
    const seen = new Set<number>();
    for (let i = 0; i < data.length; i += 4 * 97) seen.add((data[i]! << 16) | (data[i + 1]! << 8) | data[i + 2]!);
    return seen.size;
  }, png.toString("base64"));
  expect(colours).toBeGreaterThan(20);
  await download.saveAs(test.info().outputPath("save-image.png"));
});
