// The first step of `npm test` and `npm run test:e2e`: make sure the page tests have a browser
// (scripts/chromium.mjs says where it looks and how it installs one), or stop at once with one
// line saying what to install.
import { ensureBrowser } from "./chromium.mjs";

const outcome = await ensureBrowser();
if (outcome.ok) {
  if (outcome.installed) console.log(`browser: installed (${outcome.installed}): ${outcome.path}`);
} else {
  console.error(`npm test: ${outcome.message}`);
  process.exit(1);
}
