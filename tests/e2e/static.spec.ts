// The build is a static site: relative URLs only, served under any sub-path, nothing fetched
// from another host (a lecture hall without internet must work).
import { expect, test } from "./test";
import { SUBPATH_URL } from "../../playwright.config";
import { numbers, settledScene } from "./app";

test("served under a sub-path, it loads everything from there and nowhere else", async ({ page }) => {
  const requested: string[] = [];
  page.on("request", (request) => requested.push(request.url()));
  // Anything outside the app's own folder fails, as it would on a course site.
  await page.route(/.*/, (route) =>
    route.request().url().startsWith(SUBPATH_URL) ? route.continue() : route.abort("blockedbyclient"),
  );
  await page.goto(`${SUBPATH_URL}#P=0.5,0.5,2&r=0,0,-1`);
  await expect(page.getByTestId("engine")).toHaveAttribute("data-state", "ready", { timeout: 60_000 });
  await settledScene(page);
  expect((await numbers(page)).alpha).toBe(2);
  const elsewhere = requested.filter((url) => !url.startsWith(SUBPATH_URL) && !url.startsWith("data:"));
  expect(elsewhere).toEqual([]);
  // The runtime, numpy (inside the start-up snapshot, with its compiled modules) and the solver's
  // own .py files all came from the app's folder.
  for (const part of ["pyodide.asm.wasm", "numpy-snapshot", "numpy-so/", ".py"]) {
    expect(requested.some((url) => url.startsWith(SUBPATH_URL) && url.includes(part))).toBe(true);
  }
});
