// One colour per quantity, used by the 3D view, the KaTeX panels and the CSS alike.
// Chosen dark enough for WCAG AA text contrast on the light panel background.
export const COLORS = {
  r: "#c2410c", // ray direction, orange
  e12: "#1d4ed8", // edge v1→v2, blue
  e13: "#047857", // edge v1→v3, green
  n: "#7e22ce", // normal n = e12 × e13, purple
  P: "#111827", // the ray's origin
  point: "#be123c", // the crossing point
  triangle: "#64748b",
  // The ray fan (mode=fan): a hit, and the lecture's test each miss failed first.
  fanInside: "#be123c", // like the crossing point
  fanU: "#1d4ed8", // u < 0: u multiplies e12, so e12's blue
  fanV: "#047857", // v < 0: v multiplies e13, so e13's green
  fanSum: "#a16207", // u + v > 1: beyond the edge e23, amber
} as const;

export type ColorName = keyof typeof COLORS;

/** Exposes the palette to CSS as --c-r, --c-e12, … so stylesheets never repeat a colour. */
export function applyPaletteToCss(root: HTMLElement = document.documentElement): void {
  for (const [name, hex] of Object.entries(COLORS)) root.style.setProperty(`--c-${name}`, hex);
}
