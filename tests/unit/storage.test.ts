// What the page keeps in Web Storage (Python edits, the undo of Reset, the exercise score) and
// how it survives storage that is refused, full, or holds anything anybody wrote.
import { afterEach, describe, expect, it } from "vitest";
import { readItem, readJson, writeItem } from "../../web/src/offline/storage";
import { loadEdits, loadUndo, saveEdit, saveUndo } from "../../web/src/python/saved";
import { parseScore } from "../../web/src/lesson/exercise";

class MemoryStorage {
  map = new Map<string, string>();
  getItem = (k: string) => this.map.get(k) ?? null;
  setItem = (k: string, v: string) => void this.map.set(k, String(v));
  removeItem = (k: string) => void this.map.delete(k);
}
const g = globalThis as unknown as { window?: unknown };
afterEach(() => delete g.window);

describe("storage wrappers", () => {
  it("read and write where storage works", () => {
    g.window = { localStorage: new MemoryStorage(), sessionStorage: new MemoryStorage() };
    expect(writeItem("session", "k", "1")).toBe(true);
    expect(readItem("session", "k")).toBe("1");
    expect(readItem("local", "k")).toBeNull();
  });

  it("never throw where storage is refused (sandboxed iframe) or full", () => {
    g.window = {
      get localStorage(): Storage {
        throw new DOMException("denied", "SecurityError");
      },
      sessionStorage: {
        getItem: () => {
          throw new Error("broken");
        },
        setItem: () => {
          throw new DOMException("full", "QuotaExceededError");
        },
      },
    };
    expect(readItem("local", "k")).toBeNull();
    expect(writeItem("local", "k", "v")).toBe(false);
    expect(readItem("session", "k")).toBeNull();
    expect(writeItem("session", "k", "v")).toBe(false);
    expect(readJson("session", "k")).toBeUndefined();
    expect(() => saveEdit("a.py", "x", "y")).not.toThrow();
    expect(loadEdits({ "a.py": "y" })).toEqual({});
  });

  it("unparsable JSON reads as undefined", () => {
    const local = new MemoryStorage();
    g.window = { localStorage: local, sessionStorage: local };
    local.setItem("k", "{not json");
    expect(readJson("local", "k")).toBeUndefined();
  });
});

describe("Python edits", () => {
  it("are saved per file and forgotten when equal to the shipped file", () => {
    const local = new MemoryStorage();
    g.window = { localStorage: local, sessionStorage: new MemoryStorage() };
    const shipped = { "intersect.py": "a", "web.py": "b" };
    saveEdit("intersect.py", "a edited", "a");
    saveEdit("web.py", "b", "b");
    expect(loadEdits(shipped)).toEqual({ "intersect.py": "a edited" });
    saveEdit("intersect.py", "a", "a");
    expect(loadEdits(shipped)).toEqual({});
  });

  it("read back only the shipped files' names, and only sane values", () => {
    const local = new MemoryStorage();
    g.window = { localStorage: local, sessionStorage: local };
    local.setItem("raytri:python:evil.py", "x");
    local.setItem("raytri:python:web.py", "y".repeat(2_000_000));
    expect(loadEdits({ "web.py": "b" })).toEqual({});
    for (const junk of ["[1,2]", "null", '"text"', '{"web.py": 3}', '{"__proto__": "x"}', "{"]) {
      local.setItem("raytri:python-undo", junk);
      expect(loadUndo({ "web.py": "b" })).toBeNull();
    }
    saveUndo({ "web.py": "mine", "other.py": "x" });
    expect(loadUndo({ "web.py": "b" })).toEqual({ "web.py": "mine" });
  });
});

describe("exercise score", () => {
  it("accepts whole numbers with right ≤ asked, nothing else", () => {
    expect(parseScore({ right: 2, asked: 3 })).toEqual({ right: 2, asked: 3 });
    for (const bad of [null, 3, "2/3", [], { right: 4, asked: 3 }, { right: -1, asked: 3 }, { right: 1.5, asked: 3 }]) {
      expect(parseScore(bad)).toBeNull();
    }
    expect(parseScore({ right: 0, asked: Number.MAX_VALUE })).toBeNull();
  });
});
