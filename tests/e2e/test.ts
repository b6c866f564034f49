// Playwright's test and expect, with the page's test hooks switched on: window.__raytriHooks is
// set before any page script runs, in every page and frame of the test's context (the hooks,
// window.__raytri, exist only behind this flag; see web/src/debug/hooks.ts).
import { test as base } from "@playwright/test";

export { expect, type CDPSession, type Frame, type Page } from "@playwright/test";

export const test = base.extend({
  context: async ({ context }, use) => {
    await context.addInitScript(() => Object.assign(window, { __raytriHooks: true }));
    await use(context);
  },
});
