// Scene and Settings <-> URL hash: #v1=x,y,z&v2=x,y,z&v3=x,y,z&P=x,y,z&r=x,y,z&mode=…&step=…
// Numbers in any form Number() reads (2.5e-3, .5, 0x10). Pure, so it is unit-tested.
import {
  checkHandle,
  DEFAULT_SCENE,
  HANDLE_NAMES,
  numberFromText,
  type HandleName,
  type Scene,
  type Vec3,
} from "./scene";
import { exactNumber } from "./format";
import { DEFAULT_SETTINGS, SETTING_KEYS, parseSettings, settingsToParams, type Settings } from "./settings";
// The named cases, read here (not through cases/cases.ts, which builds links with toHash) so
// that #preset=name alone opens that case's scene.
import CASE_DATA from "../cases/cases.json";

const CASE_SCENES = new Map(
  (CASE_DATA as unknown as { name: string; mode: Settings["mode"]; scene: Scene }[]).map((c) => [c.name, c]),
);

/**
 * The hash's key=value pairs. Not URLSearchParams: that reads "+" as a space, and a
 * hand-typed "2.5e+3" must stay a number.
 */
export function hashParams(hash: string): Map<string, string> {
  const params = new Map<string, string>();
  for (const part of hash.replace(/^#/, "").split("&")) {
    if (!part) continue;
    const eq = part.indexOf("=");
    const [key, value] = eq < 0 ? [part, ""] : [part.slice(0, eq), part.slice(eq + 1)];
    params.set(decode(key), decode(value));
  }
  return params;
}

function decode(s: string): string {
  try {
    return decodeURIComponent(s);
  } catch {
    return s; // a stray "%" is kept as typed; the value check reports it
  }
}

const encode = (s: string): string => encodeURIComponent(s).replace(/%2C/g, ",");

export interface ParsedHash {
  scene: Scene;
  settings: Settings;
  /** One plain sentence per value that was unusable and replaced by its default. */
  problems: string[];
  /** Keys that are not the lab's (said in `problems`, left out of every link written). */
  unknownKeys: string[];
}

const MAX_SHOWN = 40; // a notice quotes at most this much of a bad value

function quote(raw: string): string {
  const shown = raw.length > MAX_SHOWN ? `${raw.slice(0, MAX_SHOWN)}…` : raw;
  return `“${shown}”`;
}

function parseVec3(name: HandleName, raw: string): Vec3 | string {
  const parts = raw.split(",");
  if (parts.length !== 3) return `needs 3 numbers separated by commas, got ${parts.length}`;
  const values = parts.map(numberFromText);
  const bad = values.findIndex((x) => !Number.isFinite(x));
  if (bad >= 0) return `${quote(parts[bad] ?? "")} is not a finite number`;
  return checkHandle(name, values);
}

export function parseHash(hash: string): ParsedHash {
  const params = hashParams(hash);
  const problems: string[] = [];
  // A known preset is the base scene (and mode, unless the link names one); the link's own
  // handles still win, as they would after the case was moved.
  const presetName = params.get("preset");
  const preset = presetName === undefined ? undefined : CASE_SCENES.get(presetName);
  if (presetName !== undefined && preset === undefined) {
    problems.push(`There is no case named ${quote(presetName)}; showing the default scene.`);
    params.delete("preset");
  }
  const scene: Record<HandleName, Vec3> = { ...(preset?.scene ?? DEFAULT_SCENE) };
  for (const name of HANDLE_NAMES) {
    const raw = params.get(name);
    params.delete(name);
    if (raw === undefined) continue;
    const parsed = parseVec3(name, raw);
    if (typeof parsed === "string") problems.push(`${name} ${parsed}; using the default ${formatDefault(name)}.`);
    else scene[name] = parsed;
  }
  const { settings, problems: settingProblems } = parseSettings(params);
  if (preset && !params.has("mode")) settings.mode = preset.mode;
  for (const key of SETTING_KEYS) params.delete(key);
  // Other keys are said once and dropped: the next link written leaves them out, so a junk key
  // is never carried into every later link and copy.
  const unknownKeys = [...params.keys()];
  const quoted = unknownKeys.slice(0, 3).map((key) => quote(key));
  if (unknownKeys.length > 0)
    problems.push(
      `${quoted.join(", ")}${unknownKeys.length > 3 ? " …" : ""} ${unknownKeys.length === 1 ? "is" : "are"} not a key of this lab's links; dropped.`,
    );
  return { scene, settings, problems: [...problems, ...settingProblems], unknownKeys };
}

const formatDefault = (name: HandleName): string => `(${DEFAULT_SCENE[name].map(exactNumber).join(", ")})`;

/** The hash for a scene and settings (only those not at their default). */
export function toHash(scene: Scene, settings: Settings = DEFAULT_SETTINGS): string {
  const parts = HANDLE_NAMES.map((name) => `${name}=${encode(scene[name].map(exactNumber).join(","))}`);
  for (const [key, value] of settingsToParams(settings)) parts.push(`${encode(key)}=${encode(value)}`);
  return `#${parts.join("&")}`;
}
