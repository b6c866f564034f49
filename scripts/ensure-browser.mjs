// The first step of `npm test` (both browsers) and `npm run test:e2e` (`-- chromium`): make sure
// the page tests have their browsers (scripts/chromium.mjs and scripts/firefox.mjs say where they
// look and how they install one), or stop at once with one line saying what to install.
//   node scripts/ensure-browser.mjs [chromium] [firefox]      → default: both
import { ensureBrowser } from "./chromium.mjs";
import { ensureFirefox } from "./firefox.mjs";

const wanted = process.argv.length > 2 ? process.argv.slice(2) : ["chromium", "firefox"];
// One `apt-get update` however many browsers apt-get installs.
const session = { updated: false };
const ensurers = { chromium: () => ensureBrowser({ session }), firefox: () => ensureFirefox({ session }) };

for (const name of wanted) {
  const ensurer = ensurers[/** @type {keyof typeof ensurers} */ (name)];
  if (!ensurer) {
    console.error(`npm test: unknown browser ${name} (chromium or firefox)`);
    process.exit(1);
  }
  const outcome = await ensurer();
  if (outcome.ok) {
    if (outcome.installed) console.log(`browser: installed (${outcome.installed}): ${outcome.path}`);
  } else {
    console.error(`npm test: ${outcome.message}`);
    process.exit(1);
  }
}
