// Applies the active theme to the page: CSS variables (state/palette.ts), which the stylesheets,
// the TeX (classes c-r, c-e12, …), the labels and the (u, v) inset read; html[data-theme]; and a
// signal the 3D view follows. Also marks html[data-present] / [data-embed] for the layout stylesheets.
import "./theme.css";
import { computed, effect, signal, type ReadonlySignal } from "@preact/signals-core";
import { applyPaletteToCss, type ThemeName } from "../state/palette";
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

  const stop = effect(() => {
    const name = theme.value;
    const { present, embed } = store.settings.value;
    applyPaletteToCss(root, name);
    root.dataset.theme = name;
    root.style.colorScheme = name === "dark" ? "dark" : "light";
    root.toggleAttribute("data-present", present);
    root.toggleAttribute("data-embed", embed);
  });

  return {
    theme,
    look,
    dispose() {
      stop();
      media?.removeEventListener("change", onMedia);
    },
  };
}
