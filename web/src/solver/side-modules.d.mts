// Types for side-modules.mjs (plain JS, so scripts/make-snapshot.mjs runs it in Node too).
export declare const FORMAT: number;
export declare function pickTableStart(length: number): number;
export declare function placeSideModules(
  Module: unknown,
  sides: { path: string; module: WebAssembly.Module }[],
  tableStart: number,
): { layout: [string, number, number][]; dsos: Record<string, unknown> };
export declare function withPreRun(
  create: (settings: unknown) => unknown,
  hook: (Module: any, settings: any) => void,
): (settings: unknown) => unknown;
export declare function solverHash(files: [string, string][]): Promise<string>;
