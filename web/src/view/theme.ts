// The 3D view's look: each material (or light) names the palette tokens of its colours
// (themed()), and applyLook sets them from state/palette.ts for the current theme, and thickens
// the lines for a projector. Like three.js examples keep their materials in a table by name and
// recolour them: no colour is ever looked up by its value.
import type { Color, Material, Object3D } from "three";
import { LineMaterial } from "three/addons/lines/LineMaterial.js";
import { colorOf, type ColorToken, type ThemeName } from "../state/palette";
import type { Stage } from "./stage";

export interface ViewLook {
  theme: ThemeName;
  /** Line widths and handle sizes are multiplied by this (presenter mode: thicker). */
  scale: number;
}

/** The Color-valued properties of a material or light, mapped to the tokens they show. */
type ColorSlots<T> = Partial<Record<{ [K in keyof T]: T[K] extends Color ? K : never }[keyof T] & string, ColorToken>>;

/**
 * Marks `target`'s colour properties with palette tokens (e.g. `{ color: "r" }`) and sets them
 * to `theme`'s colours now; applyLook keeps them in step with the theme. Returns `target`.
 */
export function themed<T extends Material | Object3D>(target: T, slots: ColorSlots<T>, theme: ThemeName = "light"): T {
  target.userData.colors = slots;
  paint(target, theme);
  return target;
}

function paint(target: Material | Object3D, theme: ThemeName): void {
  const slots = target.userData.colors as Record<string, ColorToken> | undefined;
  if (!slots) return;
  for (const [property, token] of Object.entries(slots)) {
    (target as unknown as Record<string, Color>)[property]!.set(colorOf(theme, token));
  }
}

/** Something in the view whose colours are not a material's (the fan's per-point colours). */
export interface Themeable {
  setTheme(theme: ThemeName): void;
}

type Lined = Material & { linewidth?: number };

function materialsOf(object: Object3D): Lined[] {
  const m = (object as Partial<{ material: Lined | Lined[] }>).material;
  return Array.isArray(m) ? m : m ? [m] : [];
}

/** Applies `look` to every object not yet drawn with it (cheap: a stamp per object). Runs as a
 * layout hook, after the views' own layout, before each render. */
export function applyLook(stage: Stage, look: ViewLook, others: readonly Themeable[] = []): void {
  const stamp = `${look.theme}@${look.scale}`;
  const changed = stage.scene.userData.look !== stamp;
  stage.scene.traverse((object) => {
    // Handles keep a constant size on screen (set each layout); a projector wants them bigger.
    if (object.name.startsWith("handle-")) object.scale.multiplyScalar(look.scale);
    if (object.userData.look === stamp) return;
    object.userData.look = stamp;
    paint(object, look.theme);
    for (const material of materialsOf(object)) {
      paint(material, look.theme);
      if (material instanceof LineMaterial) {
        const base = (material.userData.baseWidth ??= material.linewidth) as number;
        material.linewidth = base * look.scale;
      }
    }
  });
  if (!changed) return;
  for (const other of others) other.setTheme(look.theme);
  const bg = colorOf(look.theme, "page.bg");
  if (stage.scene.background && "isColor" in stage.scene.background) stage.scene.background.set(bg);
  stage.renderer.setClearColor(bg, 1);
  if (stage.root.dataset.theme !== look.theme) stage.root.dataset.theme = look.theme;
  stage.scene.userData.look = stamp;
}
