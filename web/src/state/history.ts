// Undo and redo as plain values: a stack of what came before and a stack of what was undone.
// Pure (no signals, no clock of its own), so the rules are unit-tested; state/actions.ts keeps
// one History in a signal and decides what an entry holds (the scene before a change).

export interface History<T> {
  /** Oldest first; the last entry is what an undo brings back. */
  readonly past: readonly T[];
  /** What redo brings back, the next one last. */
  readonly future: readonly T[];
  /** The group and time of the newest entry, so a run of small steps (key presses) is one entry. */
  readonly last: { readonly group: string; readonly at: number } | null;
}

export const EMPTY_HISTORY: History<never> = { past: [], future: [], last: null };

/** How many steps back are kept; the oldest are dropped. */
export const HISTORY_LIMIT = 100;

/** Steps of one group (the same handle nudged by the arrow keys) closer than this are one entry. */
export const GROUP_MS = 1000;

export interface RecordOptions {
  /** Steps of the same group within GROUP_MS of each other merge into the first one's entry. */
  group?: string;
  /** When the step happened (ms, any clock); needed for grouping. */
  at?: number;
  limit?: number;
}

/**
 * The history after a change away from `before`: `before` can be undone back to, and what was
 * undone can no longer be redone. A step in the same group as the newest entry, soon after it,
 * keeps that entry (it already holds the state before the run began).
 */
export function record<T>(history: History<T>, before: T, options: RecordOptions = {}): History<T> {
  const { group, at = 0, limit = HISTORY_LIMIT } = options;
  const last = group === undefined ? null : { group, at };
  const merge =
    group !== undefined &&
    history.last !== null &&
    history.last.group === group &&
    history.future.length === 0 &&
    history.past.length > 0 &&
    at - history.last.at <= GROUP_MS;
  if (merge) return { ...history, last };
  const past = [...history.past, before];
  return { past: past.length > limit ? past.slice(past.length - limit) : past, future: [], last };
}

/**
 * One step back: the entry to restore, and the history after it (with `present` kept for redo).
 * `present` is a function of the entry, so the caller saves the same kind of state it restores.
 * Null when there is nothing to undo.
 */
export function undo<T>(history: History<T>, present: (entry: T) => T): { entry: T; history: History<T> } | null {
  const entry = history.past.at(-1);
  if (entry === undefined) return null;
  return {
    entry,
    history: { past: history.past.slice(0, -1), future: [...history.future, present(entry)], last: null },
  };
}

/** One step forward again, the mirror of undo. Null when there is nothing to redo. */
export function redo<T>(history: History<T>, present: (entry: T) => T): { entry: T; history: History<T> } | null {
  const entry = history.future.at(-1);
  if (entry === undefined) return null;
  return {
    entry,
    history: { past: [...history.past, present(entry)], future: history.future.slice(0, -1), last: null },
  };
}

export const canUndo = (history: History<unknown>): boolean => history.past.length > 0;
export const canRedo = (history: History<unknown>): boolean => history.future.length > 0;
