// The SCORM package in an LMS: a host page plays the LMS's part with a real SCORM runtime
// (scorm-again's Scorm12API on window.API, or Scorm2004API on window.API_1484_11), reads the
// package's imsmanifest.xml and launches its SCO in an iframe as an LMS does (the resource's
// href + the item's parameters). The package is dist/ zipped by scripts/build-scorm.mjs (no
// rebuild) and unpacked again, so what is tested is what a teacher uploads.
import { expect, test, type Frame, type Page } from "./test";
import { copyFileSync, existsSync, mkdirSync, readFileSync, rmSync, statSync, writeFileSync } from "node:fs";
import { dirname, join } from "node:path";
import { unzipSync } from "fflate";
import { buildScorm } from "../../scripts/build-scorm.mjs";
import { serveDist } from "../../scripts/serve-dist.mjs";

const OUT = ".builds/scorm";
const LMS = `${OUT}/lms`;
const ZIP = `${OUT}/raytri-lab-scorm12.zip`;
/** The set the package is made with: three questions, a pass mark of 60 %. */
const PARAMETERS = "?scorm=1&questions=3&pass=0.6";

const HOST = `<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>A course (LMS stand-in)</title>
<script src="scorm12.js"></script><script src="scorm2004.js"></script></head>
<body><iframe id="sco" title="The SCO" style="width:1200px;height:740px;border:0"></iframe>
<script>
  const query = new URLSearchParams(location.search);
  window.__received = [];
  addEventListener("message", (e) => {
    if (e.data && typeof e.data.type === "string" && e.data.type.startsWith("raytri:")) __received.push(e.data);
  });
  if (query.get("api") === "1.2") window.API = new Scorm12API({ logLevel: 5 });
  if (query.get("api") === "2004") window.API_1484_11 = new Scorm2004API({ logLevel: 5 });
  // An attempt the learner left unfinished: the LMS hands its suspend_data back at launch.
  if (query.get("resume")) (window.API || window.API_1484_11).cmi.suspend_data = query.get("resume");
  // What an LMS does with the package: parse the manifest, launch the default organization's item.
  fetch("package/imsmanifest.xml").then((r) => r.text()).then((text) => {
    const doc = new DOMParser().parseFromString(text, "application/xml");
    if (doc.getElementsByTagName("parsererror").length > 0) throw new Error("imsmanifest.xml is not XML");
    const org = doc.querySelector("organizations").getAttribute("default");
    const item = [...doc.querySelectorAll("organization")].find((o) => o.getAttribute("identifier") === org)
      .querySelector("item[identifierref]");
    const resource = [...doc.querySelectorAll("resource")].find(
      (r) => r.getAttribute("identifier") === item.getAttribute("identifierref"));
    const href = resource.getAttribute("href");
    const parameters = item.getAttribute("parameters") || "";
    const url = href.includes("?") && parameters.startsWith("?") ? href + "&" + parameters.slice(1) : href + parameters;
    window.__launch = url;
    document.getElementById("sco").src = "package/" + url + (query.get("extra") || "");
  });
</script></body></html>`;

/** Zips dist/ into the 1.2 package unless one newer than dist/ is there, and unpacks it for the host. */
function preparePackage(): void {
  const built = statSync("dist/index.html").mtimeMs;
  if (!existsSync(ZIP) || statSync(ZIP).mtimeMs < built)
    buildScorm({ out: OUT, questions: 3, pass: 0.6, versions: ["1.2"] });
  rmSync(LMS, { recursive: true, force: true });
  for (const [name, data] of Object.entries(unzipSync(readFileSync(ZIP)))) {
    if (name.endsWith("/")) continue;
    const path = join(LMS, "package", name);
    mkdirSync(dirname(path), { recursive: true });
    writeFileSync(path, data);
  }
  copyFileSync("node_modules/scorm-again/dist/scorm12.min.js", `${LMS}/scorm12.js`);
  copyFileSync("node_modules/scorm-again/dist/scorm2004.min.js", `${LMS}/scorm2004.js`);
  writeFileSync(`${LMS}/index.html`, HOST);
}

// One worker for this file: each worker's beforeAll would unpack into the same folder while
// another worker's test is served from it.
test.describe.configure({ mode: "default" });

test.beforeAll(() => {
  test.setTimeout(300_000);
  preparePackage();
});

let server: Awaited<ReturnType<typeof serveDist>>;
test.beforeEach(async () => {
  server = await serveDist({ root: LMS, compress: false });
});
test.afterEach(async () => server.close());

type Runtime = { cmi: Record<string, unknown> };
const cmi = (page: Page, path: string) =>
  page.evaluate((path) => {
    const w = window as unknown as { API?: Runtime; API_1484_11?: Runtime };
    let node: unknown = (w.API ?? w.API_1484_11)!.cmi;
    for (const key of path.split(".")) node = (node as Record<string, unknown>)[key];
    return node;
  }, path);
const received = (page: Page) =>
  page.evaluate(() => (window as unknown as { __received: { type: string }[] }).__received);

async function launch(page: Page, query: string): Promise<Frame> {
  const errors: string[] = [];
  page.on("pageerror", (err) => errors.push(String(err)));
  (page as Page & { __errors?: string[] }).__errors = errors;
  await page.goto(`${server.url}${query}`);
  await expect.poll(() => page.frames().some((f) => f.url().includes("/package/index.html"))).toBe(true);
  const frame = page.frames().find((f) => f.url().includes("/package/index.html"))!;
  await expect(frame.getByTestId("engine")).toHaveAttribute("data-state", "ready", { timeout: 120_000 });
  return frame;
}

/** Waits for Python's answer to the question on screen; returns the right guess. */
async function rightGuess(frame: Frame): Promise<string> {
  await expect(frame.getByTestId("exercise-reveal")).toBeHidden();
  await expect(frame.getByTestId("verdict")).toHaveAttribute("data-current", "true");
  return frame.evaluate(() => {
    const r = (
      window as unknown as {
        __raytri: { store: { result: { value: { ok: true; intersect: { status: string; behind: boolean } } } } };
      }
    ).__raytri.store.result.value.intersect;
    if (r.status === "parallel" || r.status === "degenerate") return "none";
    return r.status === "inside" && !r.behind ? "hit" : "miss";
  });
}
const wrongOf = (guess: string) => (guess === "hit" ? "miss" : "hit");

test.afterEach(({ page }) => expect((page as Page & { __errors?: string[] }).__errors ?? []).toEqual([]));

test("in an LMS (SCORM 1.2): three answers put the score and the status in the runtime", async ({ page }) => {
  test.setTimeout(300_000);
  const frame = await launch(page, "?api=1.2");
  // The manifest's parameters reached the page as a query (a hash would not survive many LMSs).
  expect(await page.evaluate(() => (window as unknown as { __launch: string }).__launch)).toBe(
    `index.html${PARAMETERS}`,
  );
  expect(new URL(frame.url()).search).toBe(PARAMETERS);
  await expect(frame.getByTestId("grade-book")).toHaveText("Reporting to your course");
  await expect(frame.getByTestId("grade-book")).toHaveAttribute("data-state", "reporting");
  expect(await cmi(page, "core.lesson_status")).toBe("incomplete"); // the wrapper's start of an attempt
  // The package opens on the exercise, with its first question already dealt.
  await expect(frame.getByTestId("exercise-set")).toHaveText("Set of 3: 0 answered so far (pass mark 60 %).");

  // 1: right, with a click.
  await frame.getByTestId(`guess-${await rightGuess(frame)}`).click();
  await expect(frame.getByTestId("exercise-score")).toHaveAttribute("data-value", "1/1");
  await expect.poll(() => cmi(page, "core.score.raw")).toBe("33.33");
  expect(await cmi(page, "core.lesson_status")).toBe("incomplete");

  // 2: wrong, with the keyboard.
  await frame.getByTestId("exercise-new").click();
  await frame.getByTestId(`guess-${wrongOf(await rightGuess(frame))}`).focus();
  await page.keyboard.press("Enter");
  await expect(frame.getByTestId("exercise-score")).toHaveAttribute("data-value", "1/2");
  await expect.poll(() => cmi(page, "core.score.raw")).toBe("33.33");

  // 3: right: 2 of 3 meets 60 %.
  await frame.getByTestId("exercise-new").focus();
  await page.keyboard.press("Enter");
  await frame.getByTestId(`guess-${await rightGuess(frame)}`).click();
  await expect(frame.getByTestId("exercise-score")).toHaveAttribute("data-value", "2/3");
  await expect.poll(() => cmi(page, "core.score.raw")).toBe("66.67");
  expect(await cmi(page, "core.lesson_status")).toBe("passed");
  expect(await cmi(page, "core.score.max")).toBe("100");
  expect(await cmi(page, "suspend_data")).toBe('{"right":2,"asked":3}');
  await expect(frame.getByTestId("exercise-set")).toHaveText("Set complete: 2 of 3 right, passed (pass mark 60 %).");
  await expect(frame.getByTestId("exercise-new")).toBeDisabled();

  // The same answers as raytri:answer messages to the page around it.
  const answers = (await received(page)).filter((m) => m.type === "raytri:answer") as unknown as {
    question: number;
    right: boolean;
    scene: unknown;
    score: { raw: number; status: string };
  }[];
  expect(answers.map((a) => [a.question, a.right, a.score.raw, a.score.status])).toEqual([
    [1, true, 33.33, "incomplete"],
    [2, false, 33.33, "incomplete"],
    [3, true, 66.67, "passed"],
  ]);
  expect(answers[2]!.scene).toEqual(
    await frame.evaluate(
      () => (window as unknown as { __raytri: { store: { scene: { value: unknown } } } }).__raytri.store.scene.value,
    ),
  );

  // Leaving the page finishes the attempt (LMSFinish); the grade stays.
  await page.evaluate(() => (document.getElementById("sco") as HTMLIFrameElement).remove());
  await expect
    .poll(() => page.evaluate(() => (window as unknown as { API: { isTerminated(): boolean } }).API.isTerminated()))
    .toBe(true);
  expect(await cmi(page, "core.lesson_status")).toBe("passed");
});

test("in an LMS (SCORM 2004): a resumed attempt goes on; completion and success are reported apart", async ({
  page,
}) => {
  test.setTimeout(300_000);
  // One question was answered (wrongly) before the learner left.
  const frame = await launch(page, `?api=2004&resume=${encodeURIComponent('{"right":0,"asked":1}')}`);
  await expect(frame.getByTestId("grade-book")).toHaveText("Reporting to your course");
  await expect(frame.getByTestId("grade-book")).toHaveAttribute("data-version", "2004");
  await expect(frame.getByTestId("exercise-score")).toHaveAttribute("data-value", "0/1");
  await expect(frame.getByTestId("exercise-set")).toHaveText("Set of 3: 1 answered so far (pass mark 60 %).");
  await frame.getByTestId(`guess-${await rightGuess(frame)}`).click();
  await expect(frame.getByTestId("exercise-score")).toHaveAttribute("data-value", "1/2");
  await expect.poll(() => cmi(page, "score.raw")).toBe("33.33");
  expect(await cmi(page, "completion_status")).toBe("incomplete");
  await frame.getByTestId("exercise-new").click();
  await frame.getByTestId(`guess-${wrongOf(await rightGuess(frame))}`).click();
  await expect(frame.getByTestId("exercise-score")).toHaveAttribute("data-value", "1/3");
  await expect.poll(() => cmi(page, "completion_status")).toBe("completed");
  expect(await cmi(page, "success_status")).toBe("failed");
  expect(await cmi(page, "score.raw")).toBe("33.33");
  expect(await cmi(page, "score.scaled")).toBe("0.3333");
});

test("without an LMS the package still works and says it is not reporting", async ({ page }) => {
  test.setTimeout(300_000);
  const origin = new URL(server.url).origin;
  // origin= in the link: raytri:answer goes to that parent only (here the host page itself).
  const frame = await launch(page, `?api=none&extra=${encodeURIComponent(`#origin=${origin}`)}`);
  await expect(frame.getByTestId("grade-book")).toHaveText("Not reporting: no course grade book found");
  await expect(frame.getByTestId("grade-book")).toHaveAttribute("data-state", "not-reporting");
  await frame.getByTestId(`guess-${await rightGuess(frame)}`).click();
  await expect(frame.getByTestId("exercise-reveal")).toHaveAttribute("data-right", "true");
  await expect(frame.getByTestId("exercise-score")).toHaveAttribute("data-value", "1/1");
  await expect.poll(async () => (await received(page)).filter((m) => m.type === "raytri:answer").length).toBe(1);
  expect((await received(page)).find((m) => m.type === "raytri:answer")).toMatchObject({
    question: 1,
    right: true,
    score: { right: 1, asked: 1, questions: 3, raw: 33.33, pass: 0.6, status: "incomplete" },
  });
});
