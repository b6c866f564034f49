#!/usr/bin/env node
// Screenshots of the built app at desktop (1280×800) and phone (390×844) sizes, for looking at
// the page after a UI change. Serve dist/ first (npm run preview). Usage:
//   node scripts/screenshots.mjs [baseURL] [hash ...]     → test-results/screenshots/*.png
//   node scripts/screenshots.mjs --readme                  → README's: public/screenshot.png (desktop),
//                                                            docs/presenter-1920x1080.png, docs/phone-390x844.png
import { chromium } from "playwright-core";
import { mkdirSync, copyFileSync } from "node:fs";
import { args as chromiumArgs, executablePath } from "./chromium.mjs";

const args = process.argv.slice(2);
const readme = args.includes("--readme");
const rest = args.filter((a) => a !== "--readme");
const base = rest[0]?.startsWith("http") ? rest.shift() : "http://127.0.0.1:4173/";
const hashes = rest.length ? rest : [""];
const sizes = { desktop: { width: 1280, height: 800 }, phone: { width: 390, height: 844 } };
const out = "test-results/screenshots";
mkdirSync(out, { recursive: true });

const browser = await chromium.launch({ executablePath, args: chromiumArgs });
for (const [i, hash] of hashes.entries()) {
  for (const [name, viewport] of Object.entries(sizes)) {
    const page = await browser.newPage({ viewport, deviceScaleFactor: name === "phone" ? 2 : 1 });
    await page.goto(base + hash);
    await page.getByTestId("engine").and(page.locator('[data-state="ready"]')).waitFor({ timeout: 60_000 });
    await page.locator('[data-testid="verdict"][data-current="true"]').waitFor({ state: "attached" });
    await page.waitForTimeout(300);
    const file = `${out}/${i}-${name}.png`;
    await page.screenshot({ path: file, fullPage: name === "phone" });
    console.log(file);
    await page.close();
  }
}
if (readme) {
  copyFileSync(`${out}/0-desktop.png`, "public/screenshot.png");
  // A lecture hall's projector: presenter mode at a walkthrough step with its equation.
  const hall = await browser.newPage({ viewport: { width: 1920, height: 1080 } });
  await hall.goto(`${base}#present=1&step=8`);
  await hall.locator('[data-testid="verdict"][data-current="true"]').waitFor({ state: "attached", timeout: 60_000 });
  await hall.waitForTimeout(500);
  await hall.screenshot({ path: "docs/presenter-1920x1080.png" });
  // A phone in portrait: the first screen a student sees.
  const phone = await browser.newPage({ viewport: sizes.phone, deviceScaleFactor: 2, isMobile: true, hasTouch: true });
  await phone.goto(base);
  await phone.locator('[data-testid="verdict"][data-current="true"]').waitFor({ state: "attached", timeout: 60_000 });
  await phone.waitForTimeout(500);
  await phone.screenshot({ path: "docs/phone-390x844.png" });
  console.log("public/screenshot.png docs/presenter-1920x1080.png docs/phone-390x844.png");
}
await browser.close();
