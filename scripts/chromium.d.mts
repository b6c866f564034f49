import type { BrowserSpec } from "./find-browser.mjs";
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
export declare function reachable(url: string, ms?: number): Promise<boolean>;
export declare function ensureBrowser(deps?: {
  env?: Env;
  exists?: (path: string) => boolean;
  playwright?: () => string | undefined;
  canReach?: (url: string) => Promise<boolean>;
  run?: (command: string, args: string[], env?: Record<string, string>) => boolean;
  isRoot?: boolean;
  log?: (line: string) => void;
  session?: { updated: boolean };
}): Promise<{ ok: true; path: string; installed: string | null } | { ok: false; message: string }>;
export declare const executablePath: string | undefined;
export declare const args: string[];
