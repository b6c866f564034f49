export function buildScorm(options?: {
  dist?: string;
  out?: string;
  questions?: number;
  pass?: number;
  cases?: string[];
  versions?: ("1.2" | "2004")[];
  title?: string;
}): { paths: string[]; parameters: string; files: number };
