// The undo history as plain values: record, undo, redo, the limit and the grouping of key runs.
import { describe, expect, it } from "vitest";
import {
  canRedo,
  canUndo,
  EMPTY_HISTORY,
  GROUP_MS,
  record,
  redo,
  undo,
  type History,
} from "../../web/src/state/history";

const same = (x: number) => x;

describe("history", () => {
  it("undo brings back what was recorded, redo what was undone", () => {
    let h: History<number> = EMPTY_HISTORY;
    expect(canUndo(h)).toBe(false);
    expect(undo(h, same)).toBeNull();
    h = record(h, 1); // 1 → 2
    h = record(h, 2); // 2 → 3
    let present = 3;
    const back = undo(h, () => present)!;
    expect(back.entry).toBe(2);
    h = back.history;
    present = back.entry;
    expect(canRedo(h)).toBe(true);
    const back2 = undo(h, () => present)!;
    expect(back2.entry).toBe(1);
    h = back2.history;
    present = 1;
    expect(canUndo(h)).toBe(false);
    const forward = redo(h, () => present)!;
    expect(forward.entry).toBe(2);
    h = forward.history;
    expect(redo(h, () => 2)!.entry).toBe(3);
  });

  it("the present is saved in the shape of the entry restored", () => {
    const h = record<{ a: number; b?: number }>(EMPTY_HISTORY, { a: 1 });
    const back = undo(h, (entry) => ("b" in entry ? { a: 9, b: 9 } : { a: 9 }))!;
    expect(back.history.future).toEqual([{ a: 9 }]);
  });

  it("a new change clears what could be redone", () => {
    let h = record<number>(EMPTY_HISTORY, 1);
    h = undo(h, () => 2)!.history;
    expect(canRedo(h)).toBe(true);
    h = record(h, 1);
    expect(canRedo(h)).toBe(false);
    expect(h.past).toEqual([1]);
  });

  it("keeps at most `limit` steps, dropping the oldest", () => {
    let h: History<number> = EMPTY_HISTORY;
    for (let i = 0; i < 10; i++) h = record(h, i, { limit: 4 });
    expect(h.past).toEqual([6, 7, 8, 9]);
  });

  it("a run of steps in one group soon after each other is one entry", () => {
    let h = record<number>(EMPTY_HISTORY, 0, { group: "key:P", at: 0 });
    h = record(h, 1, { group: "key:P", at: 300 });
    h = record(h, 2, { group: "key:P", at: 600 });
    expect(h.past).toEqual([0]);
    // a pause longer than GROUP_MS, another group, or an ungrouped step starts a new entry
    h = record(h, 3, { group: "key:P", at: 600 + GROUP_MS + 1 });
    h = record(h, 4, { group: "key:v1", at: 1700 });
    h = record(h, 5);
    h = record(h, 6, { group: "key:v1", at: 1701 });
    expect(h.past).toEqual([0, 3, 4, 5, 6]);
  });

  it("an undo ends the group: the next key step is its own entry", () => {
    let h = record<number>(EMPTY_HISTORY, 0, { group: "key:P", at: 0 });
    h = record(h, 1, { group: "key:P", at: 10 });
    h = record(h, 1, { group: "key:P", at: 2000 });
    h = undo(h, () => 2)!.history;
    h = record(h, 1, { group: "key:P", at: 2100 });
    expect(h.past).toEqual([0, 1]);
  });
});
