// The guided walkthrough: keys and buttons step through the lecture, the hash follows, the
// equations carry Python's live numbers.
import { expect, test, type Page } from "./test";
import { openApp, pageErrors, settledScene, value } from "./app";

test.afterEach(({ page }) => expect(pageErrors(page)).toEqual([]));

const hashStep = (page: Page) => page.evaluate(() => /(?:^#|&)step=(\d+)/.exec(location.hash)?.[1] ?? null);

test("→/← and PageDown/PageUp step the walkthrough and the hash follows", async ({ page }) => {
  await openApp(page);
  await page.getByTestId("tab-walkthrough").click();
  const counter = page.getByTestId("step-counter");
  await expect(counter).toHaveText("Step 1 of 14");
  await expect(page.getByTestId("step-title")).toHaveText("Basics of a triangle");
  await page.keyboard.press("ArrowRight");
  await expect(page.getByTestId("step-title")).toHaveText("A more convenient view");
  await expect.poll(() => hashStep(page)).toBe("2");
  await page.keyboard.press("PageDown");
  await page.keyboard.press("PageDown");
  await expect(counter).toHaveText("Step 4 of 14");
  await expect.poll(() => hashStep(page)).toBe("4");
  await page.keyboard.press("PageUp");
  await expect(counter).toHaveText("Step 3 of 14");
  await expect(page.getByTestId("step-title")).toHaveText("Edge vectors and the normal");
  await page.keyboard.press("ArrowLeft");
  await expect(page.getByTestId("step-title")).toHaveText("A more convenient view");
  await expect.poll(() => hashStep(page)).toBe("2");
  // The buttons do the same.
  await page.getByTestId("step-next").click();
  await page.getByTestId("step-next").click();
  await expect(page.getByTestId("step-title")).toHaveText("Barycentric coordinates (u, v)");
  // The view emphasises what the step speaks about.
  await expect(page.getByTestId("view")).toHaveAttribute("data-focus", "e12 e13 p");
});

test("a link to step=N opens that step; the last steps switch to distance mode", async ({ page }) => {
  await openApp(page, "#step=11");
  await expect(page.getByTestId("step-title")).toHaveText("The inside test");
  await page.keyboard.press("ArrowRight");
  await expect(page.getByTestId("step-title")).toHaveText("Distance to the triangle, step 1");
  await expect.poll(() => page.evaluate(() => location.hash.includes("mode=distance"))).toBe(true);
  await page.keyboard.press("ArrowLeft");
  await expect.poll(() => page.evaluate(() => location.hash.includes("mode=distance"))).toBe(false);
});

test("the link's step number is the one the page shows (step=4 is Step 4 of 14)", async ({ page }) => {
  await openApp(page, "#step=4");
  await expect(page.getByTestId("step-counter")).toHaveText("Step 4 of 14");
  await expect(page.getByTestId("step-title")).toHaveText("Barycentric coordinates (u, v)");
  await page.keyboard.press("ArrowRight");
  await expect.poll(() => hashStep(page)).toBe("5");
});

test("swapping v2 and v3 on the normal step flips n", async ({ page }) => {
  await openApp(page, "#step=3");
  await settledScene(page);
  const tex = page.getByTestId("step-tex");
  await expect(tex).toContainText("(0,0,4)".replace(/,/g, ", "));
  await page.getByTestId("swap-vertices").click();
  await settledScene(page);
  await expect(tex).toContainText("(0, 0, −4)");
});

test("on the inside-test step, changing the scene updates u, v and u + v against their bounds", async ({ page }) => {
  await openApp(page, "#step=11");
  await settledScene(page);
  const tex = page.getByTestId("step-tex");
  await expect(tex).toContainText("u=0.325");
  // Move P with the keyboard (coordinates table), as a student would while on this step.
  const input = page.getByLabel("P x");
  await input.fill("2.5");
  await input.press("Enter");
  await settledScene(page);
  const u = (await value(page, "u")) as number;
  expect(u).toBeGreaterThan(1);
  await expect(tex).toContainText(`u=${String(u).slice(0, 4)}`);
  await expect(page.getByTestId("verdict")).toHaveAttribute("data-value", "outside");
});

type Vec = [number, number, number];
interface Hooks {
  store: {
    result: { value: { ok: boolean; scene: Record<string, Vec>; intersect: { normal: Vec; e12: Vec; e13: Vec } } };
  };
  view: {
    viewDirection(): Vec;
    construction(): { name: string; from: Vec; to: Vec }[];
  };
  actions: { goToStep(n: number): void; closeWalkthrough(): void };
}
const hooks = "__raytri";
const viewDirection = (page: Page) =>
  page.evaluate((k) => (window as unknown as Record<string, Hooks>)[k]!.view.viewDirection(), hooks);
const normal = (page: Page) =>
  page.evaluate((k) => (window as unknown as Record<string, Hooks>)[k]!.store.result.value.intersect.normal, hooks);
const unit = (a: Vec): Vec => {
  const l = Math.hypot(...a);
  return [a[0] / l, a[1] / l, a[2] / l];
};
const dot = (a: Vec, b: Vec) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];

test.describe("the lecture's “more convenient view”", () => {
  test("its own step turns the camera face-on, and leaving it turns it back", async ({ page }) => {
    await openApp(page, "#step=1");
    await settledScene(page);
    const before = await viewDirection(page);
    const n = unit(await normal(page));
    expect(dot(before, n)).toBeGreaterThan(-0.99); // the 3/4 view at start: not face-on
    await page.getByTestId("step-next").click();
    await expect(page.getByTestId("step-title")).toHaveText("A more convenient view");
    await expect(page.getByTestId("step-counter")).toHaveText("Step 2 of 14");
    await expect.poll(() => hashStep(page)).toBe("2");
    // The camera turns (700 ms) to look along −n, and the view's button says so.
    await expect(page.getByTestId("face-on")).toHaveAttribute("data-state", "face-on");
    expect(dot(await viewDirection(page), n)).toBeCloseTo(-1, 6);
    await expect(page.getByTestId("face-on")).toHaveText("Back to 3D view");
    // The next step (the normal) is seen in 3D again.
    await page.getByTestId("step-next").click();
    await expect(page.getByTestId("face-on")).toHaveAttribute("data-state", "free");
    const after = await viewDirection(page);
    for (let i = 0; i < 3; i++) expect(after[i]).toBeCloseTo(before[i]!, 6);
  });

  test("a link to it turns the camera once Python has the normal; reduced motion jumps", async ({ page }) => {
    await page.emulateMedia({ reducedMotion: "reduce" });
    await openApp(page, "#step=2");
    await settledScene(page);
    await expect(page.getByTestId("face-on")).toHaveAttribute("data-state", "face-on");
    expect(dot(await viewDirection(page), unit(await normal(page)))).toBeCloseTo(-1, 6);
    await expect(page.getByTestId("step-tex")).toContainText("looking along");
    // The student's own "Back" on the step is kept: leaving the step does not turn it again.
    await page.getByTestId("face-on").click();
    await expect(page.getByTestId("face-on")).toHaveAttribute("data-state", "free");
    const free = await viewDirection(page);
    await page.getByTestId("step-prev").click();
    await expect(page.getByTestId("step-counter")).toHaveText("Step 1 of 14");
    await expect(page.getByTestId("face-on")).toHaveAttribute("data-state", "free");
    expect(await viewDirection(page)).toEqual(free);
  });
});

test("the barycentric step builds p = v1 + u e12 + v e13 as arrows that end where the numbers say", async ({
  page,
}) => {
  const arrows = () =>
    page.evaluate((k) => (window as unknown as Record<string, Hooks>)[k]!.view.construction(), hooks);
  const expectBuilt = async () => {
    const scene = await settledScene(page);
    const u = (await value(page, "u")) as number;
    const v = (await value(page, "v")) as number;
    const point = (await value(page, "point")) as Vec | null;
    const e12 = scene.v2.map((x, i) => x - scene.v1[i]!) as Vec;
    const e13 = scene.v3.map((x, i) => x - scene.v1[i]!) as Vec;
    const a = scene.v1.map((x, i) => x + u * e12[i]!) as Vec;
    const p = a.map((x, i) => x + v * e13[i]!) as Vec;
    const built = await arrows();
    expect(built.map((b) => b.name)).toEqual(["v1", "u e12", "v e13"]);
    const close = (got: Vec, want: Vec) => got.forEach((x, i) => expect(x).toBeCloseTo(want[i]!, 5));
    close(built[0]!.from, [0, 0, 0]);
    close(built[0]!.to, scene.v1);
    close(built[1]!.from, scene.v1);
    close(built[1]!.to, a);
    close(built[2]!.from, a);
    close(built[2]!.to, p);
    if (point) close(built[2]!.to, point); // the last tip is the crossing Python reports
    return built;
  };
  await openApp(page, "#v1=0.5,0,0.25&step=3");
  await settledScene(page);
  expect(await arrows()).toEqual([]); // not on the normal's step
  await page.getByTestId("step-next").click();
  await expect(page.getByTestId("step-title")).toHaveText("Barycentric coordinates (u, v)");
  await expect.poll(async () => (await arrows()).length).toBe(3);
  await expectBuilt();
  // They follow the scene.
  const input = page.getByLabel("P x");
  await input.fill("1.25");
  await input.press("Enter");
  await expect.poll(async () => (await arrows())[2]?.to[0]).not.toBeCloseTo(0.5, 3);
  await expectBuilt();
  // Only while that step is open.
  await page.getByTestId("step-next").click();
  await expect.poll(arrows).toEqual([]);
  await page.getByTestId("step-prev").click();
  await expect.poll(async () => (await arrows()).length).toBe(3);
  await page.evaluate((k) => (window as unknown as Record<string, Hooks>)[k]!.actions.closeWalkthrough(), hooks);
  await expect.poll(arrows).toEqual([]);
});

test.describe("panels appear as the lecture introduces them", () => {
  test("the verdict waits for the inside test; the numbers for their steps", async ({ page }) => {
    await openApp(page, "#step=1");
    await settledScene(page);
    const verdict = page.locator('[data-panel="verdict"]');
    const solution = page.locator('[data-panel="solution"]');
    const system = page.locator('[data-panel="equation"]');
    const inverse = page.getByTestId("inverse");
    const coordinates = page.locator('[data-panel="coordinates"]');
    await expect(verdict).toBeHidden();
    await expect(solution).toBeHidden();
    await expect(system).toBeHidden();
    await expect(coordinates).toBeVisible(); // step 1: drag the vertices
    const go = (n: number) =>
      page.evaluate(
        ([k, i]) => (window as unknown as Record<string, Hooks>)[k!]!.actions.goToStep(Number(i)),
        [hooks, String(n - 1)],
      );
    await expect(page.getByTestId("step-new")).toBeHidden();
    await go(8); // Matrix form: the system, not yet its inverse
    await expect(system).toBeVisible();
    // The step says what it brought, and its button brings it into sight.
    const news = page.getByTestId("step-new");
    await expect(news).toHaveText("New on this step: The system ↓");
    await news.getByRole("button", { name: "The system ↓" }).click();
    await expect(system).toBeInViewport();
    await expect(inverse).toBeHidden();
    await expect(solution).toBeHidden();
    await go(9); // Solving with the inverse
    await expect(inverse).toBeVisible();
    await expect(solution).toBeVisible();
    await expect(verdict).toBeHidden();
    await go(11); // The inside test
    await expect(page.getByTestId("step-title")).toHaveText("The inside test");
    await expect(verdict).toBeVisible();
    // Outside the walkthrough everything shows.
    await go(1);
    await expect(verdict).toBeHidden();
    await page.getByTestId("tab-walkthrough").click();
    await expect(verdict).toBeVisible();
    await expect(solution).toBeVisible();
    await expect(system).toBeVisible();
  });

  test("“Show every panel” shows the verdict at step 1, and the link remembers it", async ({ page }) => {
    await openApp(page, "#step=1");
    const verdict = page.locator('[data-panel="verdict"]');
    await expect(verdict).toBeHidden();
    const toggle = page.getByTestId("step-show-all");
    await expect(toggle).not.toBeChecked();
    await toggle.check();
    await expect(verdict).toBeVisible();
    await expect(page.locator('[data-panel="solution"]')).toBeVisible();
    await expect.poll(() => page.evaluate(() => location.hash)).toMatch(/everything=1/);
    await page.reload();
    await expect(page.getByTestId("engine")).toHaveAttribute("data-state", "ready", { timeout: 60_000 });
    await expect(page.getByTestId("step-show-all")).toBeChecked();
    await expect(verdict).toBeVisible();
    await page.getByTestId("step-show-all").uncheck();
    await expect(verdict).toBeHidden();
  });
});

test("no step's equation is cut off at 390, 768, 1280 or 1920 wide: it fits or scrolls in a focusable box", async ({
  page,
}) => {
  test.setTimeout(600_000);
  await openApp(page, "#step=1");
  await settledScene(page);
  const count = await page.evaluate(() => document.querySelectorAll(".wt-dots button").length);
  expect(count).toBe(14);
  for (const width of [390, 768, 1280, 1920]) {
    await page.setViewportSize({ width, height: width < 500 ? 844 : 800 });
    for (let i = 0; i < count; i++) {
      await page.evaluate(
        ([k, n]) => (window as unknown as Record<string, Hooks>)[k!]!.actions.goToStep(Number(n)),
        [hooks, String(i)],
      );
      await expect(page.getByTestId("step-counter")).toHaveText(`Step ${i + 1} of ${count}`);
      await settledScene(page);
      await expect
        .poll(
          () =>
            page.getByTestId("step-tex").evaluate((box: HTMLElement) => {
              const math = box.querySelector(".katex-html");
              if (!math) return "no equation";
              const b = box.getBoundingClientRect();
              if (b.left < -0.5 || b.right > document.documentElement.clientWidth + 0.5) return "box off the page";
              if (box.scrollHeight > box.clientHeight + 1) return "cut off at the bottom";
              if (box.scrollWidth <= box.clientWidth + 1) {
                const m = math.getBoundingClientRect();
                return m.left >= b.left - 1 && m.right <= b.right + 1 ? "fits" : "cut off at the side";
              }
              const scrolls = ["auto", "scroll"].includes(getComputedStyle(box).overflowX);
              return scrolls && box.tabIndex === 0 ? "scrolls, focusable" : "overflows unreachably";
            }),
          { message: `step ${i + 1} at ${width} px` },
        )
        .toMatch(/^(fits|scrolls, focusable)$/);
    }
  }
});

test.describe("on a phone the view stays in sight while stepping the walkthrough", () => {
  for (const [width, height, how] of [
    [390, 844, "upright: a small view sticks at the top"],
    [844, 390, "landscape: side by side"],
  ] as const)
    test(`${width}×${height}, ${how}`, async ({ page }) => {
      await page.setViewportSize({ width, height });
      await openApp(page, "#step=3");
      await settledScene(page);
      const canvas = page.getByTestId("view").locator("canvas").first();
      const inViewport = async () => {
        const box = (await canvas.boundingBox())!;
        return box.y >= -0.5 && box.y + box.height <= height + 0.5 && box.height >= 80;
      };
      for (let i = 0; i < 3; i++) {
        await page.getByTestId("step-next").click(); // scrolled to it first, as a finger would
        await expect(page.getByTestId("step-counter")).toHaveText(`Step ${4 + i} of 14`);
        expect(await inViewport()).toBe(true);
        // The new step's title is not hidden under the view.
        const title = (await page.getByTestId("step-title").boundingBox())!;
        const stage = (await page.getByTestId("view").boundingBox())!;
        expect(title.y + title.height).toBeLessThanOrEqual(height);
        if (width < height) expect(title.y).toBeGreaterThanOrEqual(stage.y + stage.height - 1);
      }
      // Scrolled to the bottom of the page, the view is still there.
      await page.evaluate(() => window.scrollTo(0, document.documentElement.scrollHeight));
      expect(await inViewport()).toBe(true);
    });
});
