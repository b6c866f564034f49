import type { BrowserSpec, EnsureDeps } from "./find-browser.mjs";
type Env = Record<string, string | undefined>;
export declare const CHROMIUM: BrowserSpec;
export declare const SYSTEM_NAMES: string[];
export declare const INSTALL_HINT: string;
export declare function playwrightChromium(): string | undefined;
export declare function findChromium(deps?: {
  env?: Env;
  exists?: (path: string) => boolean;
  playwright?: () => string | undefined;
}): { path: string; source: "CHROMIUM_PATH" | "system" | "playwright" } | { path: null; problem: string };
export { reachable } from "./find-browser.mjs";
/** `playwright`: where Playwright's own Chromium would be (the finder's `own`). */
export declare function ensureBrowser(
  deps?: Omit<EnsureDeps, "own"> & { playwright?: () => string | undefined },
): Promise<{ ok: true; path: string; installed: string | null } | { ok: false; message: string }>;
export declare const executablePath: string | undefined;
export declare const args: string[];
