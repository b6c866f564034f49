// One colour per quantity, used by the 3D view, the KaTeX panels and the CSS alike, per theme.
// Each theme's colours are chosen for WCAG AA text contrast on that theme's panel background.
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
export type Palette = Readonly<Record<ColorName, string>>;

/** light: the default; dark: for dark rooms and screens; contrast: presenter mode on a projector. */
export const THEME_NAMES = ["light", "dark", "contrast"] as const;
export type ThemeName = (typeof THEME_NAMES)[number];

/** The page colours of a theme beside its quantity colours (the CSS reads both as variables). */
export interface ThemeColors {
  quantities: Palette;
  /** Page background, panel background, text, secondary text, borders; the 3D view's background. */
  page: Readonly<{
    bg: string;
    panel: string;
    ink: string;
    muted: string;
    line: string;
    ok: string;
    bad: string;
    warn: string;
  }>;
  /** Floor grid lines and axes of the 3D view. */
  grid: Readonly<{ major: string; minor: string; axes: string }>;
}

export const THEMES: Readonly<Record<ThemeName, ThemeColors>> = {
  light: {
    quantities: COLORS,
    page: {
      bg: "#f8fafc",
      panel: "#ffffff",
      ink: "#0f172a",
      muted: "#475569",
      line: "#cbd5e1",
      ok: "#15803d",
      bad: "#b91c1c",
      warn: "#92400e",
    },
    grid: { major: "#94a3b8", minor: "#dbe2ea", axes: "#64748b" },
  },
  dark: {
    quantities: {
      r: "#fb923c",
      e12: "#60a5fa",
      e13: "#34d399",
      n: "#c084fc",
      P: "#f1f5f9",
      point: "#fb7185",
      triangle: "#94a3b8",
      fanInside: "#fb7185",
      fanU: "#60a5fa",
      fanV: "#34d399",
      fanSum: "#fbbf24",
    },
    page: {
      bg: "#0b1120",
      panel: "#111827",
      ink: "#e2e8f0",
      muted: "#a3b1c6",
      line: "#334155",
      ok: "#4ade80",
      bad: "#f87171",
      warn: "#fbbf24",
    },
    grid: { major: "#475569", minor: "#1e293b", axes: "#94a3b8" },
  },
  // Black on white with saturated, darker colours: projectors wash out light tints and thin lines.
  contrast: {
    quantities: {
      r: "#b33000",
      e12: "#0033cc",
      e13: "#00663d",
      n: "#6a1b9a",
      P: "#000000",
      point: "#b0002a",
      triangle: "#333333",
      fanInside: "#b0002a",
      fanU: "#0033cc",
      fanV: "#00663d",
      fanSum: "#7a4b00",
    },
    page: {
      bg: "#ffffff",
      panel: "#ffffff",
      ink: "#000000",
      muted: "#262626",
      line: "#4d4d4d",
      ok: "#006b21",
      bad: "#b00000",
      warn: "#7a3d00",
    },
    grid: { major: "#8c8c8c", minor: "#cccccc", axes: "#333333" },
  },
};

/** Exposes a theme to CSS as --c-r, --c-e12, … and --bg, --ink, … so stylesheets never repeat a colour. */
export function applyPaletteToCss(root: HTMLElement = document.documentElement, theme: ThemeName = "light"): void {
  const colors = THEMES[theme];
  for (const [name, hex] of Object.entries(colors.quantities)) root.style.setProperty(`--c-${name}`, hex);
  for (const [name, hex] of Object.entries(colors.page)) root.style.setProperty(`--${name}`, hex);
}
