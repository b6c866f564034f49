// Colours as tokens: state/palette.ts is the only place a colour is written. The TypeScript asks
// for a token, the stylesheets read the palette's CSS variables, and the TeX uses classes.
import { readdirSync, readFileSync } from "node:fs";
import { join, relative } from "node:path";
import katex from "katex";
import { describe, expect, it } from "vitest";
import { KATEX_OPTIONS } from "../../web/src/ui/katex-block";
import { texInsideTest } from "../../web/src/lesson/steps";
import {
  colorOf,
  colorTokens,
  cssVarName,
  THEME_NAMES,
  THEMES,
  type ColorName,
  type ThemeName,
} from "../../web/src/state/palette";

const SRC = join(__dirname, "../../web/src");
const files = (ext: string) =>
  (readdirSync(SRC, { recursive: true }) as string[])
    .filter((f) => f.endsWith(ext))
    .map((f) => ({
      name: relative(SRC, join(SRC, f)).replaceAll("\\", "/"),
      text: readFileSync(join(SRC, f), "utf8"),
    }));

/** #rgb, #rgba, #rrggbb, #rrggbbaa, or three.js's 0xrrggbb. */
const HEX = /(?<![\w&])#(?:[0-9a-f]{8}|[0-9a-f]{6}|[0-9a-f]{3,4})\b|\b0x[0-9a-f]{6}\b/gi;
/** CSS colour functions and the named colours a stylesheet might slip in. */
const CSS_COLOR =
  /\b(?:rgba?|hsla?|hwb|lab|lch|oklab|oklch)\(|:\s*[^;{}]*\b(?:white|black|red|green|blue|gr[ae]y|orange|yellow|purple|silver|navy)\b/gi;

describe("colours as tokens", () => {
  it("no module but state/palette.ts writes a hex colour", () => {
    const offenders = files(".ts")
      .filter((f) => f.name !== "state/palette.ts")
      .flatMap((f) => (f.text.match(HEX) ?? []).map((m) => `${f.name}: ${m}`));
    expect(offenders).toEqual([]);
  });

  it("stylesheets take every colour from a variable (only style.css's :root fallbacks are literals)", () => {
    const offenders = files(".css").flatMap((f) => {
      const text = f.name === "style.css" ? f.text.replace(/:root\s*\{[^}]*\}/, "") : f.text;
      return [...(text.match(HEX) ?? []), ...(text.match(CSS_COLOR) ?? [])].map((m) => `${f.name}: ${m}`);
    });
    expect(offenders).toEqual([]);
  });

  it("style.css's fallbacks (before the script runs) are the light palette's page colours", () => {
    const style = files(".css").find((f) => f.name === "style.css")!.text;
    const root = /:root\s*\{([^}]*)\}/.exec(style)![1]!;
    const fallbacks = Object.fromEntries([...root.matchAll(/(--[\w-]+):\s*(#[0-9a-f]+)/gi)].map((m) => [m[1], m[2]]));
    expect(Object.keys(fallbacks).length).toBeGreaterThan(0);
    for (const [name, hex] of Object.entries(fallbacks)) {
      const token = colorTokens().find((t) => cssVarName(t) === name);
      expect(token, name).toBeDefined();
      expect(hex, name).toBe(colorOf("light", token!));
    }
  });

  it("every colour variable a stylesheet reads is one the palette sets", () => {
    const known = new Set(colorTokens().map(cssVarName));
    const used = new Set(files(".css").flatMap((f) => [...f.text.matchAll(/var\((--[\w-]+)/g)].map((m) => m[1]!)));
    expect([...used].filter((name) => !known.has(name))).toEqual([]);
  });

  it("every theme gives every token a colour, and the names of the variables are distinct", () => {
    for (const theme of THEME_NAMES)
      for (const token of colorTokens())
        expect(colorOf(theme, token), `${theme} ${token}`).toMatch(/^#[0-9a-f]{6}([0-9a-f]{2})?$/);
    const names = colorTokens().map(cssVarName);
    expect(new Set(names).size).toBe(names.length);
    expect(cssVarName("r")).toBe("--c-r");
    expect(cssVarName("page.okBg")).toBe("--ok-bg");
    expect(cssVarName("grid.major")).toBe("--grid-major");
    expect(colorOf("dark", "guide.axis")).toBe(THEMES.dark.guide.axis);
  });

  it("tex.css colours every quantity's class and the marks from the palette's variables", () => {
    const css = files(".css").find((f) => f.name === "panels/tex.css")!.text;
    const rule = (cls: string, variable: string) =>
      new RegExp(`\\.katex \\.${cls}\\s*\\{\\s*color:\\s*var\\(${variable}\\);\\s*\\}`).test(css);
    for (const name of Object.keys(THEMES.light.quantities) as ColorName[])
      expect(rule(`c-${name}`, `--c-${name}`), name).toBe(true);
    expect(rule("c-ok", "--ok")).toBe(true);
    expect(rule("c-bad", "--bad")).toBe(true);
  });

  it("the inside test's ✓ and ✗ are the theme's ok and bad, by class", () => {
    const tex = texInsideTest(1.2, 0.3, null);
    expect(tex).toContain("{\\htmlClass{c-ok}{\\checkmark}}");
    expect(tex).toContain("{\\htmlClass{c-bad}{\\times}}");
    const html = katex.renderToString(tex, { ...KATEX_OPTIONS, throwOnError: true });
    expect(html).toContain('class="enclosing c-ok"');
    expect(html).toContain('class="enclosing c-bad"');
  });

  it("the themes differ where they should (the dark guide lines are light on the dark floor)", () => {
    const lum = (theme: ThemeName, token: Parameters<typeof colorOf>[1]) =>
      parseInt(colorOf(theme, token).slice(1, 3), 16);
    expect(lum("dark", "guide.axis")).toBeGreaterThan(lum("dark", "page.bg") + 100);
    expect(lum("light", "guide.axis")).toBeLessThan(lum("light", "page.bg") - 100);
  });
});
