import type { BrowserSpec, EnsureDeps } from "./find-browser.mjs";
type Env = Record<string, string | undefined>;
export declare const INSTALL_HINT: string;
export declare const FIREFOX: BrowserSpec;
export declare function cacheDir(env?: Env): string;
export declare function puppeteerFirefox(env?: Env): string | undefined;
export declare function findFirefox(deps?: {
  env?: Env;
  exists?: (path: string) => boolean;
  own?: () => string | undefined;
}): { path: string; source: string } | { path: null; problem: string };
export declare function ensureFirefox(
  deps?: EnsureDeps,
): Promise<
  | { ok: true; path: string; installed: string | null; display: "DISPLAY" | "xvfb-run" | "headless" }
  | { ok: false; message: string }
>;
