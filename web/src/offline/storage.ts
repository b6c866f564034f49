// Web Storage that never throws: a sandboxed iframe or a browser with storage off refuses the
// mere access (SecurityError), a full quota refuses writes, and a value may be anything anybody
// wrote. Callers validate what they read; a refusal just means nothing is kept.

export type StorageKind = "local" | "session";

function area(kind: StorageKind): Storage | null {
  try {
    return kind === "local" ? window.localStorage : window.sessionStorage;
  } catch {
    return null;
  }
}

/** The stored string, or null when absent or refused. */
export function readItem(kind: StorageKind, key: string): string | null {
  try {
    return area(kind)?.getItem(key) ?? null;
  } catch {
    return null;
  }
}

/** Whether the value was stored. */
export function writeItem(kind: StorageKind, key: string, value: string): boolean {
  try {
    const storage = area(kind);
    if (!storage) return false;
    storage.setItem(key, value);
    return true;
  } catch {
    return false;
  }
}

export function removeItem(kind: StorageKind, key: string): void {
  try {
    area(kind)?.removeItem(key);
  } catch {
    // refused: nothing was kept either
  }
}

/** JSON.parse that returns undefined for anything unparsable (the caller checks the shape). */
export function readJson(kind: StorageKind, key: string): unknown {
  const text = readItem(kind, key);
  if (text === null) return undefined;
  try {
    return JSON.parse(text) as unknown;
  } catch {
    return undefined;
  }
}
