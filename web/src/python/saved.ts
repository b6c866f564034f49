// The Python tab's edits, kept in localStorage per file as they are typed, so a reload, an update
// or a crash loses nothing; and the last edits Reset discarded, for one undo. Only the shipped
// files' names are ever read back, and only strings of a sane size: storage may hold anything.
import { readItem, readJson, removeItem, writeItem } from "../offline/storage";

const PREFIX = "raytri:python:";
const UNDO = "raytri:python-undo";
/** Far beyond any solver file; a bigger value is not an edit of ours. */
const MAX_CHARS = 1_000_000;

const ok = (text: unknown): text is string => typeof text === "string" && text.length <= MAX_CHARS;

/** Saves `text` as the edit of `name`, or forgets it when it equals the shipped file. */
export function saveEdit(name: string, text: string, shipped: string | undefined): void {
  if (text === shipped) removeItem("local", PREFIX + name);
  else writeItem("local", PREFIX + name, text);
}

/** The saved edits of the shipped files that differ from them. */
export function loadEdits(shipped: Record<string, string>): Record<string, string> {
  const edits: Record<string, string> = {};
  for (const name of Object.keys(shipped)) {
    const text = readItem("local", PREFIX + name);
    if (ok(text) && text !== shipped[name]) edits[name] = text;
  }
  return edits;
}

export function forgetEdits(shipped: Record<string, string>): void {
  for (const name of Object.keys(shipped)) removeItem("local", PREFIX + name);
}

export function saveUndo(edits: Record<string, string>): void {
  writeItem("local", UNDO, JSON.stringify(edits));
}

/** The edits Reset last discarded (only names among `shipped`), or null. */
export function loadUndo(shipped: Record<string, string>): Record<string, string> | null {
  const value = readJson("local", UNDO);
  if (typeof value !== "object" || value === null || Array.isArray(value)) return null;
  const edits: Record<string, string> = {};
  for (const [name, text] of Object.entries(value as Record<string, unknown>))
    if (Object.hasOwn(shipped, name) && ok(text)) edits[name] = text;
  return Object.keys(edits).length > 0 ? edits : null;
}

export function forgetUndo(): void {
  removeItem("local", UNDO);
}
