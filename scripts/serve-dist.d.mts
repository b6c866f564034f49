export function serveDist(options?: {
  port?: number;
  headers?: Record<string, string>;
  compress?: boolean;
  root?: string;
  pages?: Record<string, string>;
}): Promise<{ url: string; close: () => Promise<void> }>;
