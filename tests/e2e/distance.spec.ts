// Distance mode: Python's closest_point on the page for a face, an edge and a vertex case.
import { expect, test } from "./test";
import { hashOf, openApp, pageErrors, settledScene, value } from "./app";

test.afterEach(({ page }) => expect(pageErrors(page)).toEqual([]));

const TRIANGLE = { v1: [0, 0, 0], v2: [2, 0, 0], v3: [0, 2, 0] } as const;

for (const { name, P, distance, closest, region } of [
  { name: "face", P: [0.5, 0.5, 1.5], distance: 1.5, closest: [0.5, 0.5, 0], region: "face" },
  { name: "edge", P: [1, -1, 1], distance: Math.SQRT2, closest: [1, 0, 0], region: "e12" },
  { name: "vertex", P: [3, -1, 1], distance: Math.sqrt(3), closest: [2, 0, 0], region: "v2" },
  { name: "edge e23", P: [2, 2, -1], distance: Math.sqrt(3), closest: [1, 1, 0], region: "e23" },
]) {
  test(`distance mode shows Python's distance, closest point and region: ${name}`, async ({ page }) => {
    const hash = hashOf({ ...TRIANGLE, P, r: [0, 0, -1] } as never) + "&mode=distance";
    await openApp(page, hash);
    await settledScene(page);
    await expect(page.getByTestId("region")).toHaveAttribute("data-value", region);
    expect(Math.abs(((await value(page, "distance")) as number) - distance)).toBeLessThan(1e-12);
    const got = (await value(page, "closest")) as number[];
    got.forEach((x, i) => expect(Math.abs(x - closest[i]!)).toBeLessThan(1e-12));
    // The foot of the perpendicular is P moved onto the plane z = 0.
    expect(await value(page, "foot")).toEqual([P[0], P[1], 0]);
    await expect(page.getByTestId("distance")).toBeVisible();
    // A true minus sign (−), never a hyphen, in what people read.
    for (const id of ["foot", "foot-uv", "closest"]) await expect(page.getByTestId(id)).not.toContainText("-");
    if (name === "edge") await expect(page.getByTestId("foot-uv")).toContainText("α = −1");
    await expect(page.getByTestId("verdict")).toBeHidden(); // the ray's verdict is not this question
  });
}

test("the mode switch turns distance mode on and off, and the hash follows", async ({ page }) => {
  await openApp(page);
  await expect(page.getByTestId("distance")).toBeHidden();
  await page.getByTestId("mode-distance").click();
  await expect(page.getByTestId("distance")).toHaveAttribute("data-value", "1.5");
  await expect.poll(() => page.evaluate(() => location.hash)).toContain("mode=distance");
  await page.getByTestId("mode-ray").click();
  await expect(page.getByTestId("distance")).toBeHidden();
  await expect.poll(() => page.evaluate(() => location.hash)).not.toContain("mode=");
});

test("the last distance step loads its edge and vertex examples and shades the region that decides", async ({
  page,
}) => {
  await openApp(page, "#step=14");
  await expect(page.getByTestId("step-counter")).toHaveText("Step 14 of 14");
  await expect(page.getByTestId("walkthrough")).toContainText("clamp the projection to the edge");
  const region = () =>
    page.evaluate(() =>
      (window as unknown as { __raytri: { view: { distanceRegion(): string | null } } }).__raytri.view.distanceRegion(),
    );
  for (const [button, name] of [
    ["step-case-distance-edge", "e12"],
    ["step-case-distance-vertex", "v2"],
    ["step-case-distance-face", "face"],
  ] as const) {
    await page.getByTestId(button).click();
    await settledScene(page);
    // The walkthrough stays on its step; Python's region is the one the plane shows stronger.
    await expect(page.getByTestId("step-counter")).toHaveText("Step 14 of 14");
    await expect(page.getByTestId("region")).toHaveAttribute("data-value", name);
    await expect.poll(region).toBe(name);
  }
  // Outside distance mode there is no map of regions.
  await page.getByTestId("step-prev").click(); // step 13 is distance mode too
  await page.getByTestId("mode-ray").click();
  await expect.poll(region).toBeNull();
});
