// 300 malformed hashes, generated from a fixed seed: the page never blanks, never raises an
// uncaught error, and no string from the hash ever becomes markup.
import { expect, test, type Page } from "./test";
import { openApp, pageErrors, prng } from "./app";

test.afterEach(({ page }) => expect(pageErrors(page)).toEqual([]));

const INJECT = [
  "<img src=x onerror=window.__pwned=1>",
  "<script>window.__pwned=1</script>",
  '"><svg/onload=window.__pwned=1>',
  "<raytri-injected></raytri-injected>",
  "javascript:window.__pwned=1",
  "<iframe srcdoc='<script>parent.__pwned=1</script>'>",
  "{{constructor.constructor('window.__pwned=1')()}}",
];
const NUMBERS = ["NaN", "Infinity", "-Infinity", "1e400", "-1e400", "1e-400", "0x10", "1_000", "", " ", "+", "-", "."];
const KEYS = ["v1", "v2", "v3", "P", "r", "mode", "step", "present", "embed", "lock", "origin", "panels"];
const KEYS_MORE = [...KEYS, "preset", "rays", "theme", "__proto__", "constructor", "", "v4", "p", "R"];

function malformedHashes(count: number): string[] {
  const rand = prng(20261212);
  const pick = <T>(items: readonly T[]): T => items[Math.floor(rand() * items.length)]!;
  const num = () => (rand() < 0.5 ? pick(NUMBERS) : String((rand() - 0.5) * 10 ** Math.floor(rand() * 12)));
  const value = (): string => {
    const kind = Math.floor(rand() * 8);
    if (kind === 0) return Array.from({ length: Math.floor(rand() * 6) }, num).join(","); // wrong counts
    if (kind === 1) return [num(), num(), num()].join(",");
    if (kind === 2) return pick(INJECT);
    if (kind === 3) return encodeURIComponent(pick(INJECT));
    if (kind === 4) return pick(["9", "a", ",", "%", "<"]).repeat(1 + Math.floor(rand() * 20_000)); // very long
    if (kind === 5) return pick(["%E0%A4%A", "%%", "%00", "\u202e", "😀,😀,😀", "&", "=", "#"]);
    if (kind === 6) return String(Math.floor(rand() * 1e6) - 5e5); // counts, steps out of range
    return pick(["fan", "ray", "distance", "dark", "1", "0", "true", "yes", ""]);
  };
  const hashes: string[] = ["#", "#&&&", "#===", "##", "#v1", "#v1=", "#" + "&".repeat(5000)];
  while (hashes.length < count) {
    const parts = Array.from({ length: 1 + Math.floor(rand() * 6) }, () => {
      const key = pick(KEYS_MORE);
      return rand() < 0.1 ? key : `${key}=${value()}`;
    });
    hashes.push("#" + parts.join(rand() < 0.9 ? "&" : pick([";", "&&", "?"])));
  }
  return hashes;
}

/** Checks the page after a hash: shown, no markup from the hash, no flag set by injected code. */
const inspect = (page: Page) =>
  page.evaluate(async () => {
    await new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve)));
    const withHandlers = [...document.querySelectorAll("*")].filter((el) =>
      [...el.attributes].some((a) => a.name.toLowerCase().startsWith("on")),
    ).length;
    return {
      pwned: (window as unknown as { __pwned?: unknown }).__pwned ?? null,
      injected: document.querySelectorAll("raytri-injected, img, iframe, object, embed, script:not([src]), svg[onload]")
        .length,
      withHandlers,
      canvas: document.querySelectorAll('[data-testid="view"] canvas').length,
      verdictText: document.getElementById("verdict-panel")?.textContent?.trim().length ?? 0,
      coordinates: document.querySelectorAll('[data-testid^="input-"]').length,
      bodyText: document.body.innerText.length,
    };
  });

function expectIntact(state: Awaited<ReturnType<typeof inspect>>, hash: string): void {
  const where = `after ${hash.slice(0, 120)}`;
  expect(state.pwned, where).toBeNull();
  expect(state.injected, where).toBe(0);
  expect(state.withHandlers, where).toBe(0);
  expect(state.canvas, where).toBe(1);
  expect(state.coordinates, where).toBe(15);
  expect(state.bodyText, where).toBeGreaterThan(100);
}

test("300 malformed hashes: never blank, no uncaught error, no injected markup", async ({ page }) => {
  test.setTimeout(480_000); // about 190 s on a loaded 2-core machine
  const hashes = malformedHashes(300);
  expect(new Set(hashes).size).toBeGreaterThan(290);
  await openApp(page);
  for (const [i, hash] of hashes.entries()) {
    if (i % 60 === 59) {
      // Every 60th hash is opened cold (parsed at start-up, not on hashchange).
      await page.goto("about:blank");
      await page.goto(`./${hash}`);
      await expect(page.getByTestId("verdict")).toBeAttached();
    } else {
      await page.evaluate((h) => (location.hash = h), hash);
    }
    expectIntact(await inspect(page), hash);
  }
  // After all that, Python still answers the scene on screen.
  await expect(page.getByTestId("engine")).toHaveAttribute("data-state", "ready", { timeout: 60_000 });
  await expect(page.getByTestId("verdict")).toHaveAttribute("data-current", "true");
});
