// Recolours the built 3D view for a theme, and thickens its lines for a projector. The views
// are built with the light palette (state/palette.ts); every colour found here is mapped from
// its light value to the theme's, so no view module needs to know about themes.
import { Color, type Material, type Object3D } from "three";
import { LineMaterial } from "three/addons/lines/LineMaterial.js";
import type { CSS2DObject } from "three/addons/renderers/CSS2DRenderer.js";
import { THEMES, type ThemeColors, type ThemeName } from "../state/palette";
import type { Stage } from "./stage";

export interface ViewLook {
  theme: ThemeName;
  /** Line widths and handle sizes are multiplied by this (presenter mode: thicker). */
  scale: number;
}

/** light hex → theme hex, for every colour a theme defines (quantities, grid, background). */
function colorMap(to: ThemeColors): Map<string, string> {
  const from = THEMES.light;
  const map = new Map<string, string>();
  const add = (a: Record<string, string>, b: Record<string, string>) => {
    for (const key of Object.keys(a)) map.set(hex(a[key]!), hex(b[key]!));
  };
  add(from.quantities, to.quantities);
  add(from.grid, to.grid);
  map.set(hex(from.page.bg), hex(to.page.bg));
  return map;
}

const _c = new Color();
const hex = (css: string): string => `#${_c.setStyle(css).getHexString()}`;

type Colored = Material & { color?: Color; linewidth?: number };
type Base = { color?: string; width?: number; colors?: Float32Array };

function materialsOf(object: Object3D): Colored[] {
  const m = (object as Partial<{ material: Colored | Colored[] }>).material;
  return Array.isArray(m) ? m : m ? [m] : [];
}

/** Applies `look` to every object not yet drawn with it (cheap: a stamp per object). Runs as a
 * layout hook, after the views' own layout, before each render. */
export function applyLook(stage: Stage, look: ViewLook): void {
  const stamp = `${look.theme}@${look.scale}`;
  const map = colorMap(THEMES[look.theme]);
  const mapped = (base: string) => map.get(base) ?? base;
  stage.scene.traverse((object) => {
    // Handles keep a constant size on screen (set each layout); a projector wants them bigger.
    if (object.name.startsWith("handle-")) object.scale.multiplyScalar(look.scale);
    if (object.userData.look === stamp) return;
    object.userData.look = stamp;
    for (const material of materialsOf(object)) {
      const base: Base = (material.userData.base ??= {
        color: material.color ? `#${material.color.getHexString()}` : undefined,
        width: material instanceof LineMaterial ? material.linewidth : undefined,
      });
      if (material.color && base.color) material.color.set(mapped(base.color));
      if (material instanceof LineMaterial && base.width) material.linewidth = base.width * look.scale;
    }
    recolorVertexColors(object, mapped);
    const element = (object as Partial<CSS2DObject>).element;
    if (element instanceof HTMLElement && element.style.color) {
      element.dataset.baseColor ??= hex(element.style.color);
      element.style.color = mapped(element.dataset.baseColor);
    }
  });
  const bg = THEMES[look.theme].page.bg;
  if (stage.scene.background instanceof Color) stage.scene.background.set(bg);
  stage.renderer.setClearColor(bg, 1);
  if (stage.root.dataset.theme !== look.theme) stage.root.dataset.theme = look.theme;
  stage.scene.userData.look = stamp;
}

/** Grid and axes helpers colour by vertex: remap each vertex colour from its light value. */
function recolorVertexColors(object: Object3D, mapped: (base: string) => string): void {
  const geometry = (object as Partial<{ geometry: { getAttribute(n: string): unknown } }>).geometry;
  const attribute = geometry?.getAttribute?.("color") as
    { array: Float32Array; count: number; needsUpdate: boolean } | undefined;
  if (!attribute) return;
  object.userData.baseColors ??= Float32Array.from(attribute.array);
  const base = object.userData.baseColors as Float32Array;
  for (let i = 0; i < attribute.count; i++) {
    _c.setRGB(base[i * 3]!, base[i * 3 + 1]!, base[i * 3 + 2]!);
    _c.set(mapped(`#${_c.getHexString()}`));
    attribute.array[i * 3] = _c.r;
    attribute.array[i * 3 + 1] = _c.g;
    attribute.array[i * 3 + 2] = _c.b;
  }
  attribute.needsUpdate = true;
}
