// A phone (390×844 and landscape): one finger drags a handle or orbits, two fingers zoom, and the
// page fits the width. Touch goes through CDP's Input.dispatchTouchEvent, as a real finger would.
import { expect, test, type CDPSession, type Page } from "./test";
import { currentScene, expectPythonMatches, openApp, pageErrors, settledScene, screen } from "./app";

test.afterEach(({ page }) => expect(pageErrors(page)).toEqual([]));
test.use({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true, deviceScaleFactor: 2 });

type Point = { x: number; y: number };
/** Fingers move together from `from` to `to` (one array entry per finger). */
async function touch(cdp: CDPSession, from: Point[], to: Point[], steps = 10): Promise<void> {
  const at = (t: number) =>
    from.map((p, i) => ({ x: p.x + (to[i]!.x - p.x) * t, y: p.y + (to[i]!.y - p.y) * t, id: i }));
  await cdp.send("Input.dispatchTouchEvent", { type: "touchStart", touchPoints: at(0) });
  for (let s = 1; s <= steps; s++)
    await cdp.send("Input.dispatchTouchEvent", { type: "touchMove", touchPoints: at(s / steps) });
  await cdp.send("Input.dispatchTouchEvent", { type: "touchEnd", touchPoints: [] });
}

async function noSideScroll(page: Page): Promise<void> {
  const { scroll, client } = await page.evaluate(() => ({
    scroll: document.documentElement.scrollWidth,
    client: document.documentElement.clientWidth,
  }));
  expect(scroll).toBeLessThanOrEqual(client);
}

test("one finger drags a vertex; Python's numbers follow", async ({ page }) => {
  await openApp(page);
  await settledScene(page);
  const cdp = await page.context().newCDPSession(page);
  const before = await currentScene(page);
  const start = await screen(page, "v2");
  await touch(cdp, [start], [{ x: start.x - 40, y: start.y - 30 }]);
  const after = await currentScene(page);
  expect(after.v2).not.toEqual(before.v2);
  expect(after.v1).toEqual(before.v1);
  expect(after.P).toEqual(before.P);
  await expectPythonMatches(page);
  await noSideScroll(page);
  await page.screenshot({ path: test.info().outputPath("phone-390x844.png") });
});

test("a finger that lands a little beside a handle still grabs it (finger-sized targets)", async ({ page }) => {
  await openApp(page);
  const cdp = await page.context().newCDPSession(page);
  const before = (await currentScene(page)).v3;
  const v3 = await screen(page, "v3");
  await touch(cdp, [{ x: v3.x + 14, y: v3.y + 14 }], [{ x: v3.x + 50, y: v3.y + 40 }]);
  expect((await currentScene(page)).v3).not.toEqual(before);
});

test("one finger on the background orbits, two fingers zoom; the scene stays put", async ({ page }) => {
  await openApp(page);
  const cdp = await page.context().newCDPSession(page);
  const scene = await currentScene(page);
  const box = (await page.getByTestId("view").boundingBox())!;
  const empty = { x: box.x + box.width - 30, y: box.y + 95 }; // sky, below the corner buttons
  const v1Before = await screen(page, "v1");
  await touch(cdp, [empty], [{ x: empty.x - 80, y: empty.y + 20 }]);
  const v1Orbited = await screen(page, "v1");
  expect(Math.hypot(v1Orbited.x - v1Before.x, v1Orbited.y - v1Before.y)).toBeGreaterThan(5);
  expect(await currentScene(page)).toEqual(scene);

  const spread = async () => {
    const [a, b] = [await screen(page, "v1"), await screen(page, "v2")];
    return Math.hypot(a.x - b.x, a.y - b.y);
  };
  const before = await spread();
  const c = { x: box.x + box.width * 0.7, y: box.y + 95 }; // empty sky: no handle or button under either finger
  await touch(
    cdp,
    [
      { x: c.x - 30, y: c.y },
      { x: c.x + 30, y: c.y },
    ],
    [
      { x: c.x - 90, y: c.y },
      { x: c.x + 90, y: c.y },
    ],
  );
  expect(await spread()).toBeGreaterThan(before * 1.2); // pinched apart: closer, bigger
  expect(await currentScene(page)).toEqual(scene);
});

test("the top bar is one row and a mode switch; the toolbar folds into a menu that a tap or the keyboard opens", async ({
  page,
}) => {
  await openApp(page);
  const header = (await page.locator("header.topbar").boundingBox())!;
  expect(header.y + header.height).toBeLessThanOrEqual(844 * 0.15);
  const menu = page.getByTestId("toolbar-menu");
  await expect(page.getByTestId("theme-toggle")).toBeHidden(); // folded away

  // A tap opens it; its buttons work; a tap outside closes it.
  await menu.tap();
  await expect(menu).toHaveAttribute("aria-expanded", "true");
  for (const id of ["undo", "redo", "reset-scene", "present-toggle", "fullscreen", "copy-link", "help-open"])
    await expect(page.getByTestId(id)).toBeVisible();
  const label = await page.getByTestId("theme-toggle").textContent();
  await page.getByTestId("theme-toggle").tap();
  await expect(page.getByTestId("theme-toggle")).not.toHaveText(label!);
  await expect(page.getByTestId("theme-toggle")).toBeVisible(); // it stays open for the next tap
  const view = (await page.getByTestId("view").boundingBox())!;
  await page.touchscreen.tap(view.x + 20, view.y + view.height - 20);
  await expect(menu).toHaveAttribute("aria-expanded", "false");
  await expect(page.getByTestId("theme-toggle")).toBeHidden();

  // By keyboard: Enter opens, Tab walks in, Enter presses, Esc closes and hands focus back.
  await menu.focus();
  await page.keyboard.press("Enter");
  await expect(page.getByTestId("undo")).toBeVisible();
  await page.keyboard.press("Tab");
  await expect(page.getByTestId("undo")).toBeFocused();
  const before = await page.locator("html").getAttribute("data-theme");
  await page.getByTestId("theme-toggle").focus();
  await page.keyboard.press("Enter");
  await expect(page.locator("html")).not.toHaveAttribute("data-theme", before!);
  await page.screenshot({ path: test.info().outputPath("phone-menu-390x844.png") });
  await page.keyboard.press("Escape");
  await expect(page.getByTestId("undo")).toBeHidden();
  await expect(menu).toBeFocused();

  // The help dialog opens from the menu and closes back into it.
  await menu.tap();
  await page.getByTestId("help-open").tap();
  await expect(page.getByTestId("help-close")).toBeVisible();
  await page.keyboard.press("Escape");
  await expect(page.getByTestId("help-close")).toBeHidden();
  await expect(page.getByTestId("help-open")).toBeVisible();
});

test("every button of the top bar, the menu, the lesson tabs and the walkthrough is a 44 px target", async ({
  page,
}) => {
  await openApp(page, "#step=3");
  await expect(page.getByTestId("walkthrough")).toBeVisible();
  await page.getByTestId("toolbar-menu").tap();
  const selector = [
    ".topbar button",
    '[data-testid="toolbar-menu-panel"] button',
    ".lesson-tabs button",
    ".wt-nav button",
  ].join(", ");
  const small: string[] = [];
  let measured = 0;
  for (const b of await page.locator(selector).all()) {
    if (!(await b.isVisible())) continue;
    const box = (await b.boundingBox())!;
    measured++;
    if (box.width < 44 || box.height < 44)
      small.push(`${(await b.getAttribute("data-testid")) ?? (await b.textContent())}: ${box.width}×${box.height}`);
  }
  expect(small).toEqual([]);
  // 4 modes, the menu and its 10 buttons, 4 tabs, Previous, Next and 14 step dots
  expect(measured).toBeGreaterThanOrEqual(30);
});

test.describe("landscape", () => {
  test.use({ viewport: { width: 844, height: 390 } });
  test("fits the width, shows the verdict, and a finger still drags", async ({ page }) => {
    await openApp(page);
    await settledScene(page);
    await noSideScroll(page);
    await expect(page.getByTestId("verdict")).toBeVisible();
    const cdp = await page.context().newCDPSession(page);
    const before = (await currentScene(page)).P;
    const P = await screen(page, "P");
    await touch(cdp, [P], [{ x: P.x + 30, y: P.y + 20 }]);
    expect((await currentScene(page)).P).not.toEqual(before);
    await page.screenshot({ path: test.info().outputPath("phone-844x390.png") });
  });
});
