type Env = Record<string, string | undefined>;
export interface BrowserSpec {
  name: string;
  pathVar: string;
  systemNames: string[];
  download: { label: string; what: string; host: (env: Env) => string; command: (env: Env) => string[] };
  aptPackages: string[];
  hint: string;
}
export interface EnsureDeps {
  env?: Env;
  exists?: (path: string) => boolean;
  own?: () => string | undefined;
  canReach?: (url: string) => Promise<boolean>;
  run?: (command: string, args: string[], env?: Record<string, string>) => boolean;
  isRoot?: boolean;
  log?: (line: string) => void;
  session?: { updated: boolean };
}
export declare function reachable(url: string, ms?: number): Promise<boolean>;
export declare function runCommand(command: string, args: string[], extraEnv?: Record<string, string>): boolean;
export declare function which(env: Env, exists: (path: string) => boolean, ...names: string[]): string | undefined;
export declare function findBrowser(
  spec: BrowserSpec,
  deps?: { env?: Env; exists?: (path: string) => boolean; own?: () => string | undefined },
): { path: string; source: string } | { path: null; problem: string };
export declare function aptInstall(
  packages: string[],
  deps: {
    env: Env;
    exists: (path: string) => boolean;
    isRoot: boolean;
    run: (command: string, args: string[], env?: Record<string, string>) => boolean;
    session: { updated: boolean };
  },
): boolean;
export declare function ensure(
  spec: BrowserSpec,
  deps?: EnsureDeps,
): Promise<{ ok: true; path: string; installed: string | null } | { ok: false; message: string }>;
