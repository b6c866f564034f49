// `npm run test:firefox`: finds or installs Firefox (scripts/firefox.mjs), then runs the Firefox
// suite (tests/firefox/) with vitest, under xvfb-run when there is no X display (headless Firefox
// has no WebGL), and prints how long it took.
import { spawnSync } from "node:child_process";
import { ensureFirefox } from "./firefox.mjs";

const started = Date.now();
const firefox = await ensureFirefox();
if (!firefox.ok) {
  console.error(`npm test: ${firefox.message}`);
  process.exit(1);
}
const vitest = ["npx", "vitest", "run", "--config", "tests/firefox/vitest.config.ts", ...process.argv.slice(2)];
const command =
  firefox.display === "xvfb-run"
    ? ["xvfb-run", "--auto-servernum", "--server-args=-screen 0 1280x1024x24", ...vitest]
    : vitest;
console.log(`firefox: ${firefox.path} (${firefox.display})`);
const [program, ...args] = command;
const result = spawnSync(/** @type {string} */ (program), args, {
  stdio: "inherit",
  env: { ...process.env, FIREFOX_PATH: firefox.path },
});
console.log(`firefox: test:firefox took ${((Date.now() - started) / 1000).toFixed(1)} s`);
process.exit(result.status ?? 1);
