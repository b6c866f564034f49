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
  // Solid mode (mode=solid): the mesh, where the ray enters and leaves it, and its voxels.
  solid: "#64748b",
  enter: "#047857", // into the solid, green
  leave: "#b91c1c", // out of it, red
  voxel: "#1d4ed8",
} as const;

export type ColorName = keyof typeof COLORS;
export type Palette = Readonly<Record<ColorName, string>>;

/** light: the default; dark: for dark rooms and screens; contrast: presenter mode on a projector. */
export const THEME_NAMES = ["light", "dark", "contrast"] as const;
export type ThemeName = (typeof THEME_NAMES)[number];

/**
 * Every colour of a theme: the quantities', the page's (the CSS reads them as variables), and the
 * 3D view's own (grid, drag guides, lights). Nothing else in web/src writes a colour literal
 * (tests/unit/colours.test.ts): the view, the TeX, the (u, v) inset and the marks ask for a token.
 */
export interface ThemeColors {
  quantities: Palette;
  /** Page and panel backgrounds, text, borders, verdict colours (ok/bad also the ✓/✗ marks); the 3D view's background is bg. */
  page: Readonly<{
    bg: string;
    panel: string;
    ink: string;
    muted: string;
    line: string;
    ok: string;
    bad: string;
    warn: string;
    /** Behind a passed / failed check of the inside test. */
    okBg: string;
    badBg: string;
    /** The notices bar (a link's values that could not be used). */
    notice: string;
    noticeLine: string;
    shadow: string;
  }>;
  /** Floor grid lines and the x y z axes of the 3D view (the axes' letters are page.muted). */
  grid: Readonly<{ major: string; minor: string; axes: string }>;
  /** A constrained drag's axis line and the drop line from the dragged handle to the floor. */
  guide: Readonly<{ axis: string; drop: string }>;
  /** The 3D view's lights and the halo around a hovered or dragged handle. */
  scene: Readonly<{ sky: string; ground: string; sun: string; halo: string }>;
}

/** The lights and the halo are the same in every theme: they shade, they do not mean anything. */
const SCENE = { sky: "#ffffff", ground: "#94a3b8", sun: "#ffffff", halo: "#f59e0b" } as const;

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
      okBg: "#f0fdf4",
      badBg: "#fef2f2",
      notice: "#fef3c7",
      noticeLine: "#f59e0b",
      shadow: "#00000033",
    },
    grid: { major: "#94a3b8", minor: "#dbe2ea", axes: "#64748b" },
    guide: { axis: "#334155", drop: "#475569" },
    scene: SCENE,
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
      solid: "#94a3b8",
      enter: "#34d399",
      leave: "#f87171",
      voxel: "#60a5fa",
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
      okBg: "#052e16",
      badBg: "#3f0d0d",
      notice: "#3b2a06",
      noticeLine: "#a16207",
      shadow: "#00000033",
    },
    grid: { major: "#475569", minor: "#1e293b", axes: "#94a3b8" },
    guide: { axis: "#cbd5e1", drop: "#94a3b8" },
    scene: SCENE,
  },
  // Black on white with saturated, darker colours: projectors wash out light tints and thin lines.
  // Every colour here is at least 7:1 on white (WCAG AAA), and on the ok and bad tints.
  contrast: {
    quantities: {
      r: "#992900",
      e12: "#0033cc",
      e13: "#005c37",
      n: "#6a1b9a",
      P: "#000000",
      point: "#9e0026",
      triangle: "#333333",
      fanInside: "#9e0026",
      fanU: "#0033cc",
      fanV: "#005c37",
      fanSum: "#7a4b00",
      solid: "#333333",
      enter: "#005c37",
      leave: "#990000",
      voxel: "#0033cc",
    },
    page: {
      bg: "#ffffff",
      panel: "#ffffff",
      ink: "#000000",
      muted: "#262626",
      line: "#4d4d4d",
      ok: "#005a1c",
      bad: "#990000",
      warn: "#7a3d00",
      okBg: "#f0fdf4",
      badBg: "#fef2f2",
      notice: "#fef3c7",
      noticeLine: "#f59e0b",
      shadow: "#00000033",
    },
    grid: { major: "#8c8c8c", minor: "#cccccc", axes: "#333333" },
    guide: { axis: "#262626", drop: "#4d4d4d" },
    scene: SCENE,
  },
};

type Groups = Omit<ThemeColors, "quantities">;
/** A colour by name: a quantity ("r", "e12", …) or "group.key" ("page.ok", "grid.major", "guide.axis", …). */
export type ColorToken = ColorName | { [G in keyof Groups]: `${G}.${keyof Groups[G] & string}` }[keyof Groups];

/** The colour of `token` in `theme`, as #rrggbb (#rrggbbaa for page.shadow). */
export function colorOf(theme: ThemeName, token: ColorToken): string {
  const dot = token.indexOf(".");
  if (dot < 0) return THEMES[theme].quantities[token as ColorName];
  const group = THEMES[theme][token.slice(0, dot) as keyof Groups] as Record<string, string>;
  return group[token.slice(dot + 1)]!;
}

const kebab = (s: string) => s.replace(/[A-Z]/g, (c) => `-${c.toLowerCase()}`);

/** The CSS custom property of a token: --c-r, --c-e12, … for quantities, --bg, --ok, … for the page, --grid-major, … */
export function cssVarName(token: ColorToken): string {
  const dot = token.indexOf(".");
  if (dot < 0) return `--c-${token}`;
  const group = token.slice(0, dot);
  const key = kebab(token.slice(dot + 1));
  return group === "page" ? `--${key}` : `--${group}-${key}`;
}

/** `var(--…)` of a token, for inline styles that must follow the theme (labels, swatches). */
export const cssVar = (token: ColorToken): string => `var(${cssVarName(token)})`;

/** Every token, quantities first. */
export function colorTokens(): ColorToken[] {
  const { quantities, ...groups } = THEMES.light;
  const tokens: ColorToken[] = Object.keys(quantities) as ColorName[];
  for (const [group, colors] of Object.entries(groups))
    for (const key of Object.keys(colors)) tokens.push(`${group}.${key}` as ColorToken);
  return tokens;
}

/** Exposes a theme to CSS as custom properties (cssVarName) so stylesheets never repeat a colour. */
export function applyPaletteToCss(root: HTMLElement = document.documentElement, theme: ThemeName = "light"): void {
  for (const token of colorTokens()) root.style.setProperty(cssVarName(token), colorOf(theme, token));
}
