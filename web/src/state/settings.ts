// The page's settings beside the Scene: the mode, the walkthrough step and how the page is
// shown (presenter, embedded, locked handles). They live in the hash with the scene
// (#…&mode=distance&step=3&present=1) and are validated here, once.
import { HANDLE_NAMES, type HandleName } from "./scene";
// The gallery's case names, for cases=… (read directly, as state/hash.ts does for preset=…).
import CASE_DATA from "../cases/cases.json";

/** The cases an exercise set may ask about: the gallery's ray cases. */
export const EXERCISE_CASES: readonly string[] = (CASE_DATA as { name: string; mode: string }[])
  .filter((c) => c.mode === "ray")
  .map((c) => c.name);
/** The longest exercise set (questions=N). */
export const MAX_QUESTIONS = 100;
/** The pass mark when the link names none: 80 % of the set. */
export const DEFAULT_PASS = 0.8;

export const MODES = ["ray", "distance", "fan", "solid"] as const;
export type Mode = (typeof MODES)[number];
export const THEMES = ["light", "dark"] as const;
export type Theme = (typeof THEMES)[number];
/** The solid's mesh (mode=solid): a built-in one, or "file" for the user's own STL. */
export const MESHES = ["cube", "bunny", "torus", "lprism", "file"] as const;
export type MeshName = (typeof MESHES)[number];

/** The page's panels by their data-panel name (web/index.html), for panels=… in the hash. */
export const PANEL_NAMES = [
  "tabs",
  "walkthrough",
  "gallery",
  "python",
  "exercise",
  "verdict",
  "distance",
  "uv-inset",
  "solution",
  "equation",
  "coordinates",
  "solid",
] as const;
/** What embed mode shows when panels=… is not given: the results only. */
export const EMBED_DEFAULT_PANELS = ["verdict", "solution"] as const;

/** origin=… that was not an origin: no parent is heard and nothing is posted (fail closed). */
export const NO_PARENT = "none";

/** The largest ray fan (mode=fan). */
export const MAX_RAYS = 100_000;
/** The widest cone of the fan, its half-angle in degrees. */
export const MAX_CONE = 85;

export interface Settings {
  /** ray: one ray P + αr; distance: point-to-triangle distance (r = n̂); fan: many rays from P; solid: a ray through a mesh. */
  mode: Mode;
  /** The walkthrough step shown (0-based), or null when the walkthrough is closed. */
  step: number | null;
  /** Presenter mode for a projector. */
  present: boolean;
  /** The walkthrough shows every panel at once, not each as its step introduces it. */
  everything: boolean;
  /** Embedded in a course page: only the scene and the results. */
  embed: boolean;
  /** Handles the user may not move (an embedding page's choice). */
  lock: readonly HandleName[];
  /** The only parent origin an embedded page talks to, null for any, NO_PARENT for none. */
  origin: string | null;
  /** Which panels an embedded page shows, or null for the default set. */
  panels: readonly string[] | null;
  /** A named scene from the cases gallery, or null. */
  preset: string | null;
  /** The number of rays in the fan (mode=fan). */
  rays: number;
  /** The fan's cone half-angle in degrees, or null to fit the triangle as seen from P. */
  cone: number | null;
  /** A theme chosen by the user, or null to follow prefers-color-scheme. */
  theme: Theme | null;
  /** The mesh of solid mode; "file" means the user's own STL (which no link can carry). */
  mesh: MeshName;
  /** Launched from a SCORM package (scorm=1, set by its manifest): report to the course's grade book. */
  scorm: boolean;
  /** How many questions the exercise set has (null: no end, unless `cases` gives one per case). */
  questions: number | null;
  /** The pass mark of the set, as a fraction (pass=0.8 is 80 %). */
  pass: number;
  /** The exercise asks about these gallery cases in turn instead of random scenes (null: random). */
  cases: readonly string[] | null;
}

export const DEFAULT_SETTINGS: Settings = {
  mode: "ray",
  step: null,
  present: false,
  everything: false,
  embed: false,
  lock: [],
  origin: null,
  panels: null,
  preset: null,
  rays: 1000,
  cone: null,
  theme: null,
  mesh: "cube",
  scorm: false,
  questions: null,
  pass: DEFAULT_PASS,
  cases: null,
};

export const SETTING_KEYS = Object.keys(DEFAULT_SETTINGS) as (keyof Settings)[];

/** A parsed value, or the reason the text is unusable. */
type Parsed<T> = { value: T } | { error: string };
type Parser<K extends keyof Settings> = (raw: string) => Parsed<Settings[K]>;

const ok = <T>(value: T): Parsed<T> => ({ value });
const fail = (error: string): Parsed<never> => ({ error });

const oneOf =
  <T extends string>(values: readonly T[]) =>
  (raw: string): Parsed<T> =>
    (values as readonly string[]).includes(raw) ? ok(raw as T) : fail(`is not one of ${values.join(", ")}`);

const flag = (raw: string): Parsed<boolean> =>
  ["1", "true", ""].includes(raw) ? ok(true) : ["0", "false"].includes(raw) ? ok(false) : fail("is not 1 or 0");

const integer =
  (min: number, max: number) =>
  (raw: string): Parsed<number> => {
    const n = Number(raw);
    return raw.trim() !== "" && Number.isInteger(n) && n >= min && n <= max
      ? ok(n)
      : fail(`is not a whole number from ${min} to ${max}`);
  };

const list = (raw: string): string[] => raw.split(",").filter(Boolean);

const PARSERS: { [K in keyof Settings]: Parser<K> } = {
  mode: oneOf(MODES),
  // Counted from 1 in the link, as the page shows it ("Step 3 of 13" is step=3); 0-based inside.
  step: (raw) => {
    const parsed = integer(1, 100)(raw);
    return "value" in parsed ? ok(parsed.value - 1) : parsed;
  },
  present: flag,
  everything: flag,
  embed: flag,
  lock: (raw) => {
    const bad = list(raw).find((n) => !(HANDLE_NAMES as readonly string[]).includes(n));
    return bad === undefined ? ok(list(raw) as HandleName[]) : fail(`is not a list of ${HANDLE_NAMES.join(", ")}`);
  },
  origin: (raw) => {
    if (raw === NO_PARENT) return ok(NO_PARENT);
    try {
      const { origin } = new URL(raw);
      if (origin !== "null" && /^https?:\/\//.test(origin)) return ok(origin);
    } catch {
      // not a URL at all: refused below
    }
    return fail("is not an origin such as https://lms.example.edu");
  },
  panels: (raw) => {
    const names = list(raw);
    const known = names.filter((n) => (PANEL_NAMES as readonly string[]).includes(n));
    if (known.length === 0) return fail(`names no panel (${PANEL_NAMES.join(", ")})`);
    if (known.length < names.length) return fail(`has unknown names (panels are ${PANEL_NAMES.join(", ")})`);
    return ok(known);
  },
  preset: (raw) => (/^[a-z0-9-]{1,40}$/.test(raw) ? ok(raw) : fail("is not a case name")),
  rays: integer(1, MAX_RAYS),
  cone: integer(1, MAX_CONE),
  theme: oneOf(THEMES),
  mesh: oneOf(MESHES),
  scorm: flag,
  questions: integer(1, MAX_QUESTIONS),
  pass: (raw) => {
    // A fraction (0.8) or a percentage (80%): teachers write both.
    const percent = raw.trim().endsWith("%");
    const n = Number(percent ? raw.trim().slice(0, -1) : raw) / (percent ? 100 : 1);
    return raw.trim() !== "" && Number.isFinite(n) && n >= 0 && n <= 1
      ? ok(n)
      : fail("is not a pass mark from 0 to 1 (such as 0.8) or a percentage (80%)");
  },
  cases: (raw) => {
    const names = list(raw);
    const bad = names.find((n) => !EXERCISE_CASES.includes(n));
    if (names.length === 0 || bad !== undefined)
      return fail(`is not a list of the exercise's cases (${EXERCISE_CASES.join(", ")})`);
    return ok(names);
  },
};

/** Reads the settings from the hash's parameters; every unusable value is named in `problems`. */
export function parseSettings(params: ReadonlyMap<string, string>): { settings: Settings; problems: string[] } {
  const settings: Record<string, unknown> = { ...DEFAULT_SETTINGS };
  const problems: string[] = [];
  for (const key of SETTING_KEYS) {
    const raw = params.get(key);
    if (raw === undefined) continue;
    const parsed = PARSERS[key](raw);
    if ("value" in parsed) settings[key] = parsed.value;
    else if (key === "origin") {
      // An origin that cannot be read must not mean "any parent": nobody is heard instead.
      settings.origin = NO_PARENT;
      problems.push(`origin “${shorten(raw)}” ${parsed.error}; no embedding page will be heard.`);
    } else problems.push(`${key} “${shorten(raw)}” ${parsed.error}; ignored.`);
  }
  return { settings: settings as unknown as Settings, problems };
}

const shorten = (raw: string): string => (raw.length > 40 ? `${raw.slice(0, 40)}…` : raw);

/** The panel names to show, or null for all of them. */
export function shownPanels(settings: Pick<Settings, "embed" | "panels">): readonly string[] | null {
  return settings.panels ?? (settings.embed ? EMBED_DEFAULT_PANELS : null);
}

/**
 * Whether the walkthrough's and presenter mode's page-wide keys act: not in an embedded page
 * that shows no lesson tabs (its keys belong to the course page around it).
 */
export function lessonKeysEnabled(settings: Pick<Settings, "embed" | "panels">): boolean {
  const shown = shownPanels(settings);
  return !settings.embed || (shown !== null && (shown.includes("tabs") || shown.includes("walkthrough")));
}

/** The hash parameters for the settings that differ from the defaults, in a stable order. */
export function settingsToParams(settings: Settings): [string, string][] {
  const params: [string, string][] = [];
  for (const key of SETTING_KEYS) {
    const value = settings[key];
    if (JSON.stringify(value) === JSON.stringify(DEFAULT_SETTINGS[key])) continue;
    if (value === null) continue;
    const text =
      key === "step"
        ? String((value as number) + 1)
        : typeof value === "boolean"
          ? "1"
          : Array.isArray(value)
            ? value.join(",")
            : String(value);
    params.push([key, text]);
  }
  return params;
}

export const sameSettings = (a: Settings, b: Settings): boolean =>
  SETTING_KEYS.every((key) => JSON.stringify(a[key]) === JSON.stringify(b[key]));
