// How this project launches Chromium, shared by Playwright's config and the scripts:
// $CHROMIUM_PATH, else Debian's /usr/bin/chromium, else Playwright's own browser.
import { existsSync } from "node:fs";

/** @type {string | undefined} */
export const executablePath =
  process.env.CHROMIUM_PATH ?? (existsSync("/usr/bin/chromium") ? "/usr/bin/chromium" : undefined);

/** Headless flags for machines with no GPU and no outside network. */
export const args = [
  "--no-sandbox",
  "--disable-gpu",
  "--disable-background-networking",
  "--disable-component-update",
  "--disable-sync",
  "--no-first-run",
  // WebGL through SwiftShader, since there is no GPU.
  "--use-angle=swiftshader",
  "--enable-unsafe-swiftshader",
];
