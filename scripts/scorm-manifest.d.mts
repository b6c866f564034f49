export const EXERCISE_CASES: string[];
export function launchParameters(set?: { questions?: number; pass?: number; cases?: string[] }): string;
export function launchUrl(href: string, parameters: string): string;
export function manifest(options: {
  version: "1.2" | "2004";
  title: string;
  parameters: string;
  pass: number;
  files: string[];
  href?: string;
  identifier?: string;
}): string;
