// The cases gallery: named scenes a student must meet, defined once in cases.json (which
// tests/py/test_cases.py also reads, to check each caption's claim against Python).
import type { Scene } from "../state/scene";
import { DEFAULT_SETTINGS, type Settings } from "../state/settings";
import { toHash } from "../state/hash";
import data from "./cases.json";

export interface Case {
  name: string;
  title: string;
  /** One sentence: what to notice. */
  caption: string;
  mode: "ray" | "distance";
  scene: Scene;
}

export const CASES: readonly Case[] = data as unknown as Case[];

export const findCase = (name: string | null): Case | undefined => CASES.find((c) => c.name === name);

/** The permalink hash of a case: its scene, its mode and preset=name (other settings kept). */
export function caseHash(c: Case, settings: Settings = DEFAULT_SETTINGS): string {
  return toHash(c.scene, { ...settings, mode: c.mode, preset: c.name, step: null });
}
