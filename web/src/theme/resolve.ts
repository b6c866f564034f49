// Which theme the page shows: presenter mode → high contrast; else the user's choice; else the
// system's (prefers-color-scheme). Pure, so it is unit-tested.
import type { ThemeName } from "../state/palette";
import type { Settings } from "../state/settings";

export function resolveTheme(settings: Pick<Settings, "present" | "theme">, prefersDark: boolean): ThemeName {
  if (settings.present) return "contrast";
  return settings.theme ?? (prefersDark ? "dark" : "light");
}

/** The theme button's next choice: follow the system → light → dark → follow the system. */
export function nextThemeChoice(theme: Settings["theme"]): Settings["theme"] {
  return theme === null ? "light" : theme === "light" ? "dark" : null;
}
