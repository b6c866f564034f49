// Offline: after one visit the service worker has precached the build, Pyodide and numpy; with
// the network off a reload still reaches "Python ready" and solves. Needs the real service
// worker, which the other specs block.
import { expect, test } from "./test";
import { expectPythonMatches, openApp, pageErrors } from "./app";

test.use({ serviceWorkers: "allow" });
test.afterEach(({ page }) => expect(pageErrors(page)).toEqual([]));

test("load once, go offline, reload: Python starts from the cache and solves", async ({ page, context }) => {
  test.setTimeout(180_000);
  await openApp(page);
  // Everything precached (Workbox's install finished; the page got onOfflineReady).
  await expect(page.locator("html")).toHaveAttribute("data-offline", "ready", { timeout: 120_000 });
  const manifest = await page.evaluate(async () => {
    const link = document.querySelector<HTMLLinkElement>('link[rel="manifest"]');
    return link ? ((await (await fetch(link.href)).json()) as { name: string; icons: { sizes: string }[] }) : null;
  });
  expect(manifest?.name).toBe("Ray–Triangle Lab");
  expect(manifest?.icons.map((i) => i.sizes)).toEqual(expect.arrayContaining(["192x192", "512x512"]));
  const cached = await page.evaluate(async () => {
    const urls: string[] = [];
    for (const name of await caches.keys()) for (const r of await (await caches.open(name)).keys()) urls.push(r.url);
    return urls;
  });
  for (const file of [/pyodide\.asm\.wasm/, /python_stdlib\.zip/, /numpy-[^/]*\.whl/, /index\.html/, /web-[^/]*\.py/])
    expect(
      cached.some((u) => file.test(u)),
      String(file),
    ).toBe(true);

  await context.setOffline(true);
  await page.reload();
  await expect(page.getByTestId("engine")).toHaveAttribute("data-state", "ready", { timeout: 90_000 });
  await page.getByTestId("handle-P").focus();
  await page.keyboard.press("ArrowLeft");
  await expectPythonMatches(page);
  expect(await page.evaluate(() => navigator.onLine)).toBe(false);
});
