// Locked handles (lock=… in the link, an embedding page's choice) stay put on every input path,
// and the page says why; only the embedding page itself may move them.
import { expect, test, type Page } from "./test";
import { currentScene, openApp, pageErrors, settledScene, type Scene, screen } from "./app";

test.afterEach(({ page }) => expect(pageErrors(page)).toEqual([]));

const ALL = "#lock=v1,v2,v3,P,r";
const DEFAULT: Scene = { v1: [0, 0, 0], v2: [2, 0, 0], v3: [0, 2, 0], P: [0.5, 0.5, 1.5], r: [0.1, 0.1, -1] };

async function expectRefused(page: Page, why: RegExp): Promise<void> {
  await expect(page.getByTestId("notices")).toBeVisible();
  await expect(page.getByTestId("notices")).toContainText(why);
  expect(await currentScene(page)).toEqual(DEFAULT);
}

test("a drag of a locked handle says so and neither moves it nor orbits", async ({ page }) => {
  await openApp(page, ALL);
  const camera = () =>
    page.evaluate(() =>
      (window as unknown as { __raytri: { view: { viewDirection(): number[] } } }).__raytri.view.viewDirection(),
    );
  const look = await camera();
  const start = await screen(page, "P");
  await page.mouse.move(start.x, start.y);
  await page.mouse.down();
  for (let i = 1; i <= 8; i++) await page.mouse.move(start.x + 10 * i, start.y - 5 * i);
  await page.mouse.up();
  await expectRefused(page, /P is fixed by this page and cannot be moved/);
  expect(await camera()).toEqual(look);
});

test("arrow keys on a locked handle say so", async ({ page }) => {
  await openApp(page, ALL);
  await page.getByTestId("handle-P").focus();
  await page.keyboard.press("ArrowRight");
  await expectRefused(page, /P is fixed by this page: moving P was not applied/);
});

test("typed coordinates of a locked handle are read-only and labelled locked", async ({ page }) => {
  await openApp(page, ALL);
  const box = page.getByTestId("input-P-x");
  await expect(box).toHaveJSProperty("readOnly", true);
  await box.focus();
  await page.keyboard.type("7");
  await page.keyboard.press("Enter");
  expect(await currentScene(page)).toEqual(DEFAULT);
  await expect(page.getByTestId("handle-P")).toHaveAttribute("aria-label", /locked/);
});

test("the (u, v) dot does not move a locked P", async ({ page }) => {
  await openApp(page, "#lock=P");
  await settledScene(page);
  const box = (await page.getByTestId("uv-dot").boundingBox())!;
  const [x, y] = [box.x + box.width / 2, box.y + box.height / 2];
  await page.mouse.move(x, y);
  await page.mouse.down();
  for (let i = 1; i <= 8; i++) await page.mouse.move(x + 8 * i, y - 4 * i);
  await page.mouse.up();
  await expectRefused(page, /P is fixed by this page/);
});

test("the walkthrough's swap button does not swap locked vertices", async ({ page }) => {
  await openApp(page, `${ALL}&step=3`);
  await page.getByTestId("swap-vertices").click();
  await expectRefused(page, /fixed by this page: swapping v2 and v3 was not applied/);
});

test("a case does not replace a locked scene", async ({ page }) => {
  await openApp(page, ALL);
  await page.getByTestId("tab-gallery").click();
  await page.getByTestId("case-parallel").click();
  await expectRefused(page, /fixed by this page: the case “.*” was not applied/);
});

test("the exercise's new scene does not replace a locked scene", async ({ page }) => {
  await openApp(page, ALL);
  await page.getByTestId("tab-exercise").click();
  await page.getByTestId("exercise-new").click();
  await expectRefused(page, /fixed by this page: a new exercise scene was not applied/);
});

test("a pasted link keeps the locked handles (and the lock) and moves the others", async ({ page }) => {
  await openApp(page, "#lock=P");
  await page.evaluate(() => (location.hash = "#P=9,9,9&v2=3,0,0"));
  await expect(page.getByTestId("notices")).toContainText(/P is fixed by this page: kept as it was/);
  await expect.poll(async () => (await currentScene(page)).v2).toEqual([3, 0, 0]);
  expect((await currentScene(page)).P).toEqual(DEFAULT.P);
});

test("running the Python tab never moves a locked handle", async ({ page }) => {
  await openApp(page, ALL);
  await page.getByTestId("tab-python").click();
  await expect(page.getByTestId("python-run")).toBeEnabled({ timeout: 30_000 });
  await page.getByTestId("python-run").click();
  await expect(page.getByTestId("python-status")).toHaveAttribute("data-state", /shipped|edited/);
  expect(await currentScene(page)).toEqual(DEFAULT);
});

test("locked handles wear a marker and a tooltip; one line says what can be moved", async ({ page }) => {
  await openApp(page, "#lock=v1");
  await expect(page.getByTestId("lock-v1")).toBeVisible();
  await expect(page.getByTestId("lock-P")).toBeHidden();
  await expect(page.getByTestId("view")).toHaveAttribute("data-locked", "v1");
  const ring = await page.evaluate(() =>
    (window as unknown as { __raytri: { view: { drawnColor(n: string): string | null } } }).__raytri.view.drawnColor(
      "lock-v1",
    ),
  );
  expect(ring).toMatch(/^#[0-9a-f]{6}$/);
  await expect(page.getByTestId("lock-hint")).toHaveText("You can move v2, v3, P and r · v1 is fixed by this page", {
    useInnerText: true,
  });
  const v1 = await screen(page, "v1");
  await page.mouse.move(v1.x, v1.y);
  await expect(page.getByTestId("view")).toHaveAttribute("title", "v1 is fixed by this page");
  const P = await screen(page, "P");
  await page.mouse.move(P.x, P.y);
  await expect(page.getByTestId("view")).toHaveAttribute("title", "");
  // without locks: no marker, no line
  await page.goto("./#lock=");
  await page.reload(); // a new hash alone keeps the page's locks: load it afresh
  await expect(page.getByTestId("view")).toHaveAttribute("data-locked", "");
  await expect(page.getByTestId("lock-hint")).toBeHidden();
  await expect(page.getByTestId("lock-v1")).toBeHidden();
});

test("undo never moves a locked handle", async ({ page }) => {
  await openApp(page, "#lock=v1");
  await page.getByTestId("input-P-x").fill("1");
  await page.getByTestId("input-P-x").press("Enter");
  await page.getByTestId("reset-scene").click();
  await page.getByTestId("undo").click();
  await expect.poll(async () => (await currentScene(page)).P).toEqual([1, 0.5, 1.5]);
  expect((await currentScene(page)).v1).toEqual(DEFAULT.v1);
});
