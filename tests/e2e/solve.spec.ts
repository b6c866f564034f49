// The page shows Python's answers: permalinks, boundary cases and explanations.
import { expect, test } from "./test";
import { expectPythonMatches, hashOf, numbers, openApp, pageErrors, settledScene, value } from "./app";

test.afterEach(({ page }) => expect(pageErrors(page)).toEqual([]));

test("loads, reaches engine ready and shows the default scene's answer", async ({ page }) => {
  await openApp(page);
  await expectPythonMatches(page);
  await expect(page.getByTestId("verdict")).toHaveAttribute("data-value", "inside");
  await expect(page.getByTestId("engine")).toContainText(/numpy 2\.4\.3/);
});

test("a permalink shows its α, u, v, matrix, inverse and both crossing points", async ({ page }) => {
  await openApp(page, hashOf({ v1: [0, 0, 0], v2: [4, 0, 0], v3: [0, 4, 0], P: [1, 2, 5], r: [0, 0, -1] }));
  await settledScene(page);
  expect(await numbers(page)).toEqual({ alpha: 5, u: 0.25, v: 0.5 });
  expect(await value(page, "matrix")).toEqual([
    [0, 4, 0],
    [0, 0, 4],
    [1, 0, 0],
  ]);
  expect(await value(page, "inverse")).toEqual([
    [0, 0, 1],
    [0.25, 0, 0],
    [0, 0.25, 0],
  ]);
  expect(await value(page, "point")).toEqual([1, 2, 0]);
  expect(await value(page, "point_uv")).toEqual([1, 2, 0]);
  const verdict = page.getByTestId("verdict");
  await expect(verdict).toHaveAttribute("data-value", "inside");
  await expect(verdict).toHaveAttribute("data-boundary", "");
  await expect(verdict).toHaveAttribute("data-behind", "false");
  await expect(verdict).toContainText(/inside/i);
});

test("numbers in any form Number() reads", async ({ page }) => {
  await openApp(page, "#v1=0,0,0&v2=4e0,0,0&v3=0,0x4,0&P=1,2,5e+0&r=0,0,-1");
  await settledScene(page);
  expect(await numbers(page)).toEqual({ alpha: 5, u: 0.25, v: 0.5 });
});

test("a ray through a vertex is inside, at that vertex, even with awkward decimals", async ({ page }) => {
  // P sits straight above v2; 0.1, 0.7 and 0.3 are not exact in binary.
  await openApp(
    page,
    hashOf({ v1: [0.1, 0.7, 0.3], v2: [1.3, 0.7, 0.3], v3: [0.1, 1.9, 0.3], P: [1.3, 0.7, 2.1], r: [0, 0, -0.7] }),
  );
  await settledScene(page);
  const verdict = page.getByTestId("verdict");
  await expect(verdict).toHaveAttribute("data-value", "inside");
  await expect(verdict).toHaveAttribute("data-boundary", "v2");
  await expect(verdict).toContainText(/vertex v2/);
});

test("a crossing on edge e23 is inside, on that edge", async ({ page }) => {
  await openApp(page, hashOf({ v1: [0, 0, 0], v2: [2, 0, 0], v3: [0, 2, 0], P: [1, 1, 1], r: [0, 0, -1] }));
  await settledScene(page);
  await expect(page.getByTestId("verdict")).toHaveAttribute("data-boundary", "e23");
  await expect(page.getByTestId("verdict")).toContainText(/edge e23/);
});

test("a miss past an edge is outside and says which test failed", async ({ page }) => {
  await openApp(page, hashOf({ P: [-0.5, 0.5, 1], r: [0, 0, -1] }));
  await settledScene(page);
  await expect(page.getByTestId("verdict")).toHaveAttribute("data-value", "outside");
  await expect(page.getByTestId("verdict")).toContainText(/u < 0/);
});

test("a crossing behind the ray's origin is flagged", async ({ page }) => {
  await openApp(page, hashOf({ P: [0.5, 0.5, 1], r: [0, 0, 1] }));
  await settledScene(page);
  const verdict = page.getByTestId("verdict");
  await expect(verdict).toHaveAttribute("data-behind", "true");
  await expect(verdict).toHaveAttribute("data-value", "inside"); // Python's status, unchanged
  // What people read: a miss, first and in the miss colour; u, v only as the side note.
  await expect(verdict.locator(".verdict-line")).toHaveText(/Miss: the triangle is behind P, α < 0/);
  await expect(verdict).toHaveAttribute("data-tone", "outside");
  await expect(verdict.locator("li").first()).toContainText("The line through P would cross inside: u, v pass");
  await expect(verdict).toContainText(/behind the ray's origin/);
  // The crossing marker is hollow and faint.
  const label = page.locator('[data-label="p"]');
  await expect(label).toHaveAttribute("data-behind", "true");
  expect(((await numbers(page)).alpha as number) < 0).toBe(true);
});

test("a parallel ray explains that the matrix has no inverse", async ({ page }) => {
  await openApp(page, hashOf({ P: [0.5, 0.5, 1], r: [1, 0.5, 0] }));
  await settledScene(page);
  const verdict = page.getByTestId("verdict");
  await expect(verdict).toHaveAttribute("data-value", "parallel");
  await expect(verdict).toContainText(/parallel/i);
  await expect(verdict).toContainText(/no inverse/i);
  expect(await value(page, "inverse")).toBeNull();
  expect(await value(page, "alpha")).toBeNull();
  expect(await value(page, "point")).toBeNull();
});

test("a degenerate triangle explains that n = 0", async ({ page }) => {
  await openApp(page, hashOf({ v1: [0, 0, 0], v2: [1, 1, 0], v3: [2, 2, 0] }));
  await settledScene(page);
  const verdict = page.getByTestId("verdict");
  await expect(verdict).toHaveAttribute("data-value", "degenerate");
  await expect(verdict).toContainText(/degenerate/i);
  await expect(verdict).toContainText(/collinear/i);
  expect(await value(page, "u")).toBeNull();
});

test("far from the triangle the verdict is exact: clear misses are misses, whatever the tolerance", async ({
  page,
}) => {
  for (const [hash, status] of [
    ["#v1=0,0,0&v2=1,0,0&v3=0,1,0&P=-3,-3,1e17&r=0,0,-1", "outside"],
    ["#v1=0,0,0&v2=1,0,0&v3=0,1,0&P=1000,0.25,1e20&r=0,0,-1", "outside"],
    ["#v1=0,0,0&v2=1e20,0,0&v3=0,1e-20,0&P=1e19,-1e-21,1&r=0,0,-1", "outside"],
  ] as const) {
    await openApp(page, hash);
    await settledScene(page);
    await expect(page.getByTestId("verdict")).toHaveAttribute("data-value", status);
  }
});

test("where floats and exact arithmetic disagree, the verdict is exact and one line says so", async ({ page }) => {
  await openApp(page, "#v1=0,0,0&v2=0.1,0,0&v3=0,0.3,0&P=0.01,0.27,1&r=0,0,-1");
  await settledScene(page);
  await expect(page.getByTestId("verdict")).toHaveAttribute("data-value", "inside");
  await expect(page.getByTestId("verdict")).toHaveAttribute("data-boundary", "e23");
  const note = page.getByTestId("float-note");
  await expect(note).toBeVisible();
  await expect(note).toHaveAttribute("data-decided-by", "exact");
  await expect(note).toContainText("Floats alone would say “outside”");
  // An ordinary scene: floats decide, no note.
  await openApp(page, "#P=0.5,0.5,1.5");
  await settledScene(page);
  await expect(page.getByTestId("float-note")).toBeHidden();
});
