export declare function parseHeadersFile(text: string): { pattern: string; headers: [string, string][] }[];
export declare function headersFor(
  rules: { pattern: string; headers: [string, string][] }[],
  path: string,
): Record<string, string>;
export declare function serveHosted(options?: {
  root?: string;
  prefix?: string;
  port?: number;
  headersFile?: string;
}): Promise<{ url: string; setRoot: (dir: string) => void; close: () => Promise<void> }>;
