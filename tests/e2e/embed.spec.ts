// Embedding: the app (127.0.0.1) in an iframe of a course page on another origin (localhost,
// the other test port), driven by the postMessage API through the example page in the repo.
import { expect, test, type Frame, type Page } from "./test";
import { SUBPATH_URL } from "../../playwright.config";
import { cramer, expectClose, openApp, pageErrors, type Scene } from "./app";

const APP = `http://127.0.0.1:${Number(process.env.E2E_PORT ?? 4173)}/`;
/** The same static build on the other port, as "localhost": a different origin. */
const PARENT_BASE = SUBPATH_URL.replace("127.0.0.1", "localhost");
const PARENT_ORIGIN = new URL(PARENT_BASE).origin;
const EXAMPLE = `${PARENT_BASE}embed-example.html?app=${encodeURIComponent(APP)}`;

type Counts = { accepted: number; rejected: number; ignored: number };
const appFrame = async (page: Page): Promise<Frame> => {
  await expect.poll(() => page.frames().some((f) => f.url().startsWith(APP))).toBe(true);
  return page.frames().find((f) => f.url().startsWith(APP))!;
};
const counts = (frame: Frame) =>
  frame.evaluate(() => (window as unknown as { __raytri: { embed: { counts: Counts } } }).__raytri.embed.counts);
const frameScene = (frame: Frame) =>
  frame.evaluate(
    () => (window as unknown as { __raytri: { store: { scene: { value: Scene } } } }).__raytri.store.scene.value,
  );
const received = (page: Page) =>
  page.evaluate(() => (window as unknown as { __received: { type: string; scene?: Scene }[] }).__received);

test("the example course page drives the lab with raytri:set and shows Python's raytri:result", async ({ page }) => {
  const errors: string[] = [];
  page.on("pageerror", (e) => errors.push(String(e)));
  await page.goto(EXAMPLE);
  expect(new URL(page.url()).origin).not.toBe(new URL(APP).origin);
  await expect(page.getByTestId("ready")).toHaveText("Python ready", { timeout: 60_000 });
  const frame = await appFrame(page);
  expect(new URL(frame.url()).hash).toContain(`origin=${encodeURIComponent(PARENT_ORIGIN)}`);

  await page.getByLabel("x").fill("0.25");
  await page.getByLabel("y").fill("1.25");
  await page.getByLabel("z").fill("2");
  await page.getByTestId("send").click();
  await expect(page.getByTestId("alpha")).toHaveAttribute("data-scene", /"P":\[0.25,1.25,2\]/);
  const scene = await frameScene(frame);
  expect(scene.P).toEqual([0.25, 1.25, 2]);
  const expected = cramer(scene);
  expectClose(Number(await page.getByTestId("alpha").textContent()), expected.alpha);
  expectClose(Number(await page.getByTestId("u").textContent()), expected.u);
  expectClose(Number(await page.getByTestId("v").textContent()), expected.v);
  // the same numbers the lab itself shows (its data-value hooks), digit for digit
  const inLab = page.frameLocator("#lab");
  await expect(inLab.getByTestId("verdict")).toHaveAttribute("data-current", "true");
  expect(Number(await inLab.getByTestId("alpha").getAttribute("data-value"))).toBe(
    Number(await page.getByTestId("alpha").textContent()),
  );

  // raytri:get is answered with a raytri:result for the current scene
  const before = (await received(page)).length;
  await page.getByTestId("get").click();
  await expect.poll(async () => (await received(page)).slice(before).map((m) => m.type)).toContain("raytri:result");
  const last = (await received(page)).at(-1)!;
  expect(last.scene).toEqual(scene);
  expect((await received(page)).filter((m) => m.type === "raytri:ready")).toHaveLength(1);
  expect(await counts(frame)).toMatchObject({ accepted: 2, rejected: 0 });
  expect(errors).toEqual([]);
});

test("malformed messages are ignored and counted, never thrown; the lab keeps answering", async ({ page }) => {
  await page.goto(EXAMPLE);
  await expect(page.getByTestId("ready")).toHaveText("Python ready", { timeout: 60_000 });
  const frame = await appFrame(page);
  const frameErrors: string[] = [];
  page.on("console", (m) => m.type() === "error" && frameErrors.push(m.text()));
  const sceneBefore = await frameScene(frame);
  await page.evaluate(() => {
    const target = (document.getElementById("lab") as HTMLIFrameElement).contentWindow!;
    const bad: unknown[] = [
      { type: "raytri:set", scene: { P: [0, 0, "1; alert(1)"] } },
      { type: "raytri:set", scene: { r: [0, 0, 0] } },
      { type: "raytri:set", scene: "P=1,2,3" },
      { type: "raytri:eval", code: "document.body.remove()" },
      { type: "raytri:set", scene: { P: [1, 2] } },
    ];
    for (const m of bad) target.postMessage(m, "*");
    target.postMessage("not an object", "*");
    target.postMessage({ type: "someone-else" }, "*");
  });
  await expect.poll(() => counts(frame)).toMatchObject({ rejected: 5 });
  expect((await counts(frame)).ignored).toBeGreaterThanOrEqual(2);
  expect(await frameScene(frame)).toEqual(sceneBefore);
  await page.getByTestId("send").click(); // still alive
  await expect(page.getByTestId("alpha")).toHaveAttribute("data-scene", /"P":\[0.5,0.5,1.5\]/);
  expect(frameErrors).toEqual([]);
});

test("origin= is honoured: another parent origin is neither heard nor posted to", async ({ page }) => {
  await page.goto(EXAMPLE);
  await expect(page.getByTestId("ready")).toHaveText("Python ready", { timeout: 60_000 });
  await page.evaluate((app) => {
    const frame = document.createElement("iframe");
    frame.id = "other";
    frame.src = `${app}#embed=1&origin=${encodeURIComponent("https://lms.example.edu")}`;
    const got: unknown[] = [];
    (window as unknown as { __other: unknown[] }).__other = got;
    window.addEventListener("message", (e) => e.source === frame.contentWindow && got.push(e.data));
    document.body.append(frame);
  }, APP);
  const other = page.frameLocator("#other");
  await expect(other.getByTestId("engine")).toHaveAttribute("data-state", "ready", { timeout: 60_000 });
  await expect(other.getByTestId("verdict")).toHaveAttribute("data-current", "true");
  const frame = page.frames().find((f) => f.name() === "" && f.url().includes("lms.example.edu"))!;
  const before = await frameScene(frame);
  await page.evaluate(() =>
    (document.getElementById("other") as HTMLIFrameElement).contentWindow!.postMessage(
      { type: "raytri:set", scene: { P: [1, 1, 1] } },
      "*",
    ),
  );
  await expect.poll(async () => (await counts(frame)).ignored).toBeGreaterThanOrEqual(1);
  expect((await counts(frame)).accepted).toBe(0);
  expect(await frameScene(frame)).toEqual(before);
  // ready and results were posted to https://lms.example.edu only: this page received nothing
  expect(await page.evaluate(() => (window as unknown as { __other: unknown[] }).__other)).toEqual([]);
});

test("locked handles cannot be dragged in the iframe; P and r can", async ({ page }) => {
  await page.goto(EXAMPLE);
  await expect(page.getByTestId("ready")).toHaveText("Python ready", { timeout: 60_000 });
  const frame = await appFrame(page);
  const box = (await page.locator("#lab").boundingBox())!;
  const drag = async (name: string, dx: number, dy: number) => {
    const s = await frame.evaluate(
      (n) =>
        (
          window as unknown as { __raytri: { view: { screenPosition(n: string): { x: number; y: number } } } }
        ).__raytri.view.screenPosition(n),
      name,
    );
    const [x, y] = [box.x + s.x + 1, box.y + s.y + 1]; // +1: the iframe's border
    await page.mouse.move(x, y);
    await page.mouse.down();
    for (let i = 1; i <= 8; i++) await page.mouse.move(x + (dx * i) / 8, y + (dy * i) / 8);
    await page.mouse.up();
  };
  const before = await frameScene(frame);
  await drag("v2", 40, -30);
  const after = await frameScene(frame);
  expect(after.v1).toEqual(before.v1);
  expect(after.v2).toEqual(before.v2);
  expect(after.v3).toEqual(before.v3);
  await drag("P", 30, 20);
  expect((await frameScene(frame)).P).not.toEqual(before.P);
});

test("an origin= that is not an origin fails closed: no parent is heard or posted to", async ({ page }) => {
  await page.goto(`${EXAMPLE}&options=${encodeURIComponent("embed=1&origin=localhost:8794")}`);
  const frame = await appFrame(page);
  const inLab = page.frameLocator("#lab");
  await expect(inLab.getByTestId("engine")).toHaveAttribute("data-state", "ready", { timeout: 60_000 });
  await expect(inLab.getByTestId("notices")).toContainText("no embedding page will be heard");
  const before = await frameScene(frame);
  await page.getByLabel("x").fill("1");
  await page.getByTestId("send").click(); // the example page sends raytri:set to the lab
  await expect.poll(async () => (await counts(frame)).ignored).toBeGreaterThanOrEqual(1);
  expect((await counts(frame)).accepted).toBe(0);
  expect(await frameScene(frame)).toEqual(before);
  expect(await received(page)).toEqual([]); // neither raytri:ready nor any result was posted
});

test("the embedding page may set a handle it locked", async ({ page }) => {
  await page.goto(`${EXAMPLE}&options=${encodeURIComponent("embed=1&lock=v1,v2,v3,P,r")}`);
  await expect(page.getByTestId("ready")).toHaveText("Python ready", { timeout: 60_000 });
  const frame = await appFrame(page);
  await page.getByLabel("x").fill("0.75");
  await page.getByLabel("y").fill("0.25");
  await page.getByLabel("z").fill("3");
  await page.getByTestId("send").click();
  await expect.poll(async () => (await frameScene(frame)).P).toEqual([0.75, 0.25, 3]);
  await expect(page.getByTestId("alpha")).toHaveAttribute("data-scene", /"P":\[0.75,0.25,3\]/);
});

test("locked handles refuse the keyboard and typed coordinates too", async ({ page }) => {
  await openApp(page, "#lock=v1,v2,v3");
  await page.getByTestId("handle-v1").focus();
  await page.keyboard.press("ArrowRight");
  await page.getByTestId("input-v2-x").focus();
  await page.keyboard.type("7");
  await page.keyboard.press("Enter");
  await page.getByTestId("handle-P").focus();
  await page.keyboard.press("ArrowRight");
  const scene = await page.evaluate(
    () => (window as unknown as { __raytri: { store: { scene: { value: Scene } } } }).__raytri.store.scene.value,
  );
  expect(scene.v1).toEqual([0, 0, 0]);
  expect(scene.v2).toEqual([2, 0, 0]);
  expect(scene.P).toEqual([0.6, 0.5, 1.5]);
  await expect(page.getByTestId("input-v2-x")).toHaveJSProperty("readOnly", true);
  await expect(page.getByTestId("handle-v1")).toHaveAttribute("aria-label", /locked/);
  expect(pageErrors(page)).toEqual([]);
});

test("?embed=1 in the query is accepted; panels= picks what shows; no page scroll", async ({ page }) => {
  await openApp(page, "?embed=1&panels=verdict");
  await expect(page.locator("html")).toHaveAttribute("data-embed", "");
  await expect(page.getByTestId("verdict")).toBeVisible();
  await expect(page.getByTestId("alpha")).toBeHidden();
  await expect(page.getByTestId("input-v1-x")).toBeHidden();
  await expect(page.getByTestId("copy-link")).toBeHidden();
  expect(await page.evaluate(() => location.hash)).toContain("embed=1");
  expect(pageErrors(page)).toEqual([]);
});

const SIZES: [number, number][] = [
  [320, 320],
  [480, 360],
  [800, 500],
];
for (const [width, height] of SIZES) {
  test(`embed fills a ${width}×${height} iframe with no page scroll`, async ({ page }) => {
    await page.goto(EXAMPLE);
    await page
      .locator("#lab")
      .evaluate((el, [w, h]) => Object.assign(el.style, { width: `${w}px`, height: `${h}px` }), [width, height]);
    await expect(page.getByTestId("ready")).toHaveText("Python ready", { timeout: 60_000 });
    const frame = await appFrame(page);
    const inLab = page.frameLocator("#lab");
    await expect(inLab.getByTestId("verdict")).toBeVisible();
    await expect(inLab.getByTestId("view")).toBeVisible();
    const size = await frame.evaluate(() => ({
      scrollW: document.documentElement.scrollWidth,
      scrollH: document.documentElement.scrollHeight,
      w: document.documentElement.clientWidth,
      h: document.documentElement.clientHeight,
      view: document.querySelector<HTMLElement>('[data-testid="view"]')!.getBoundingClientRect().height,
    }));
    expect(size.scrollW).toBeLessThanOrEqual(size.w);
    expect(size.scrollH).toBeLessThanOrEqual(size.h);
    expect(size.view).toBeGreaterThan(height * 0.4);
    await page.locator("#lab").screenshot({ path: test.info().outputPath(`embed-${width}x${height}.png`) });
  });
}

test("at 600×450 a locked vertex is marked, a drag of it says so, the view keeps ≥ 55 % and no panel is cut off", async ({
  page,
}) => {
  await page.goto(EXAMPLE);
  await page.locator("#lab").evaluate((el) => Object.assign(el.style, { width: "600px", height: "450px" }));
  await expect(page.getByTestId("ready")).toHaveText("Python ready", { timeout: 60_000 });
  const frame = await appFrame(page);
  const inLab = page.frameLocator("#lab");
  await expect(inLab.getByTestId("verdict")).toHaveAttribute("data-current", "true");
  await expect(inLab.getByTestId("lock-v1")).toBeVisible();
  await expect(inLab.getByTestId("lock-P")).toBeHidden();
  await expect(inLab.getByTestId("lock-hint")).toHaveText(
    "You can move P and r · v1, v2 and v3 are fixed by this page",
    { useInnerText: true },
  );

  const layout = () =>
    frame.evaluate(() => {
      const shown = [...document.querySelectorAll<HTMLElement>("[data-panel]")].filter(
        (el) => el.offsetParent !== null,
      );
      const { innerWidth: w, innerHeight: h } = window;
      return {
        h,
        view: document.querySelector<HTMLElement>('[data-testid="view"]')!.getBoundingClientRect().height,
        panels: shown.map((el) => el.dataset.panel),
        cut: shown
          .map((el) => [el.dataset.panel, el.getBoundingClientRect()] as const)
          .filter(([, r]) => r.top < 0 || r.left < 0 || r.bottom > h + 0.5 || r.right > w + 0.5)
          .map(([name]) => name),
        scroll: document.documentElement.scrollHeight - document.documentElement.clientHeight,
      };
    });
  const check = async () => {
    const at = await layout();
    expect(at.panels).toEqual(["verdict", "solution"]);
    expect(at.view / at.h).toBeGreaterThanOrEqual(0.55);
    expect(at.cut).toEqual([]);
    expect(at.scroll).toBeLessThanOrEqual(0);
  };
  await check();

  // A drag of a locked vertex says so (and neither moves it nor orbits); the notice pushes nothing out.
  const before = await frameScene(frame);
  const box = (await page.locator("#lab").boundingBox())!;
  const s = await frame.evaluate(() =>
    (
      window as unknown as { __raytri: { view: { screenPosition(n: string): { x: number; y: number } } } }
    ).__raytri.view.screenPosition("v1"),
  );
  const [x, y] = [box.x + s.x + 1, box.y + s.y + 1];
  await page.mouse.move(x, y);
  await page.mouse.down();
  for (let i = 1; i <= 8; i++) await page.mouse.move(x + 5 * i, y - 3 * i);
  await page.mouse.up();
  await expect(inLab.getByTestId("notices")).toBeVisible();
  await expect(inLab.getByTestId("notices")).toContainText("v1 is fixed by this page");
  expect(await frameScene(frame)).toEqual(before);
  await check();
  await page.locator("#lab").screenshot({ path: test.info().outputPath("embed-600x450-locked.png") });
});

test.describe("sandboxed iframes", () => {
  const sandboxed = async (page: Page, sandbox: string) => {
    await page.goto(`${PARENT_BASE}embed-example.html?app=${encodeURIComponent("about:blank")}`);
    await page.evaluate(
      ([app, sb]) => {
        const frame = document.createElement("iframe");
        frame.id = "sb";
        frame.setAttribute("sandbox", sb!);
        frame.style.width = "600px";
        frame.style.height = "400px";
        frame.src = `${app}#embed=1`;
        const got: { type: string }[] = [];
        (window as unknown as { __sb: unknown[] }).__sb = got;
        window.addEventListener("message", (e) => e.source === frame.contentWindow && got.push(e.data));
        document.body.prepend(frame);
      },
      [APP, sandbox],
    );
    return page.frameLocator("#sb");
  };

  test('sandbox="allow-scripts allow-same-origin": Python starts and results are posted', async ({ page }) => {
    const lab = await sandboxed(page, "allow-scripts allow-same-origin");
    await expect(lab.getByTestId("engine")).toHaveAttribute("data-state", "ready", { timeout: 60_000 });
    await expect(lab.getByTestId("verdict")).toHaveAttribute("data-value", "inside");
    await expect
      .poll(() => page.evaluate(() => (window as unknown as { __sb: { type: string }[] }).__sb.map((m) => m.type)))
      .toEqual(expect.arrayContaining(["raytri:ready", "raytri:result"]));
  });

  test('sandbox="allow-scripts" alone: the page says plainly that it cannot start, instead of hanging', async ({
    page,
  }) => {
    const lab = await sandboxed(page, "allow-scripts");
    const plain = lab.getByText(/cannot start|could not start/i).first();
    await expect(plain).toBeVisible({ timeout: 30_000 });
    await page.locator("#sb").screenshot({ path: test.info().outputPath("sandbox-allow-scripts.png") });
  });
});

test("in an embed without the lesson tabs, P and →/← are the course page's keys, not the lab's", async ({ page }) => {
  await openApp(page, "#embed=1&step=2");
  await page.locator("body").click({ position: { x: 5, y: 5 } });
  await page.keyboard.press("p");
  await page.keyboard.press("ArrowRight");
  await expect(page.locator("html")).not.toHaveAttribute("data-present", "");
  const step = await page.evaluate(
    () =>
      (window as unknown as { __raytri: { store: { settings: { value: { step: number | null } } } } }).__raytri.store
        .settings.value.step,
  );
  expect(step).toBe(1); // as the link set it (0-based inside the store)
  // With the tabs shown, the keys are the lab's again.
  await openApp(page, "#embed=1&panels=tabs,walkthrough,verdict&step=2");
  await page.locator("body").click({ position: { x: 5, y: 5 } });
  await page.keyboard.press("p");
  await expect(page.locator("html")).toHaveAttribute("data-present", "");
});
