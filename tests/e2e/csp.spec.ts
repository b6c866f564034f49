// The build under a strict Content-Security-Policy (README, "Embedding it"): served by a plain
// sirv server that sends the header on every response, the app reaches ready and solves.
import { expect, test } from "./test";
import { serveDist } from "../../scripts/serve-dist.mjs";
import { cramer, expectClose, numbers, settledScene } from "./app";

/** The policy README documents for embedding sites; no 'unsafe-eval', no inline scripts. */
export const CSP = [
  "default-src 'self'",
  "script-src 'self' 'wasm-unsafe-eval'",
  "worker-src 'self'",
  "style-src 'self' 'unsafe-inline'",
  "object-src 'none'",
  "base-uri 'none'",
  "frame-ancestors *",
].join("; ");

let server: Awaited<ReturnType<typeof serveDist>>;
test.beforeAll(async () => {
  server = await serveDist({ headers: { "Content-Security-Policy": CSP } });
});
test.afterAll(async () => server.close());

test("under a strict Content-Security-Policy the app reaches ready and solves", async ({ page }) => {
  const violations: string[] = [];
  const errors: string[] = [];
  page.on("pageerror", (err) => errors.push(String(err)));
  page.on("console", (message) => {
    if (/Content Security Policy|Refused to/i.test(message.text())) violations.push(message.text());
  });
  const response = await page.goto(`${server.url}#P=0.4,0.3,2&r=0.05,0,-1`);
  expect(response?.headers()["content-security-policy"]).toBe(CSP);
  await expect(page.getByTestId("engine")).toHaveAttribute("data-state", "ready", { timeout: 60_000 });
  const scene = await settledScene(page);
  const expected = cramer(scene);
  const got = await numbers(page);
  expectClose(got.u, expected.u);
  expectClose(got.v, expected.v);
  // The policy was enforced, and nothing the app needs was refused.
  expect(await page.evaluate(() => document.querySelectorAll(".katex").length)).toBeGreaterThan(0);
  expect(violations).toEqual([]);
  expect(errors).toEqual([]);
});
