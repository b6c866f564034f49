// Applies the active theme to the page: CSS variables (state/palette.ts), html[data-theme],
// the colours inside KaTeX (which bakes the light palette into inline styles), and a signal the
// 3D view follows. Also marks html[data-present] / [data-embed] for the layout stylesheets.
import "./theme.css";
import { computed, effect, signal, type ReadonlySignal } from "@preact/signals-core";
import { applyPaletteToCss, COLORS, THEMES, type ThemeName } from "../state/palette";
import type { Store } from "../state/store";
import type { ViewLook } from "../view/theme";
import { resolveTheme } from "./resolve";

/** Presenter mode's line and handle thickness, relative to the normal view. */
export const PRESENT_SCALE = 1.8;

export interface ThemeHandle {
  theme: ReadonlySignal<ThemeName>;
  look: ReadonlySignal<ViewLook>;
  dispose(): void;
}

export function mountTheme(store: Store, root: HTMLElement = document.documentElement): ThemeHandle {
  const media = window.matchMedia?.("(prefers-color-scheme: dark)");
  const prefersDark = signal(media?.matches ?? false);
  const onMedia = (event: MediaQueryListEvent) => (prefersDark.value = event.matches);
  media?.addEventListener("change", onMedia);

  const theme = computed(() => resolveTheme(store.settings.value, prefersDark.value));
  const look = computed<ViewLook>(() => ({
    theme: theme.value,
    scale: store.settings.value.present ? PRESENT_SCALE : 1,
  }));

  const texStyle = document.createElement("style");
  texStyle.dataset.owner = "theme";
  document.head.append(texStyle);

  const stop = effect(() => {
    const name = theme.value;
    const { present, embed } = store.settings.value;
    applyPaletteToCss(root, name);
    root.dataset.theme = name;
    root.style.colorScheme = name === "dark" ? "dark" : "light";
    root.toggleAttribute("data-present", present);
    root.toggleAttribute("data-embed", embed);
    texStyle.textContent = texOverrides(name);
  });

  return {
    theme,
    look,
    dispose() {
      stop();
      media?.removeEventListener("change", onMedia);
      texStyle.remove();
    },
  };
}

/**
 * KaTeX writes \color{#c2410c} as style="color:#c2410c": for another theme, each light colour is
 * overridden with its quantity's CSS variable, so TeX follows the theme like everything else.
 */
function texOverrides(name: ThemeName): string {
  if (name === "light") return "";
  return Object.keys(THEMES.light.quantities)
    .map((key) => `.katex [style*="color:${COLORS[key as keyof typeof COLORS]}"]{color:var(--c-${key})!important}`)
    .join("\n");
}
