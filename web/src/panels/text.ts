// Plain-text numbers for the panels: formatNumber's digits, with a true minus sign (−).
import { formatNumber, formatVec } from "../state/format";

export const showNumber = (x: number | null | undefined, digits?: number): string =>
  formatNumber(x, digits).replaceAll("-", "−");

export const showVec = (v: readonly number[] | null | undefined, digits?: number): string =>
  formatVec(v, digits).replaceAll("-", "−");
