// The data flows one way: only state/actions.ts writes the store. The type system says so
// (Store's signals are ReadonlySignal); this test also catches a cast around it.
import { readdirSync, readFileSync, statSync } from "node:fs";
import { join, relative } from "node:path";
import { describe, expect, it } from "vitest";

const SRC = join(__dirname, "../../web/src");
const files = (dir: string): string[] =>
  readdirSync(dir).flatMap((name) => {
    const path = join(dir, name);
    return statSync(path).isDirectory() ? files(path) : /\.ts$/.test(name) ? [path] : [];
  });
const STORE_FIELDS = "scene|settings|result|engine|notices|dragging|fan|late|current|fanCurrent|solid|exercise|history";
const WRITE = new RegExp(`\\b(?:store\\.)?(?:${STORE_FIELDS})\\.value\\s*(?:=(?!=)|\\+=|-=)`);

describe("one way in", () => {
  it("no module but state/actions.ts writes a store signal", () => {
    const writers = files(SRC)
      .filter((path) => relative(SRC, path) !== join("state", "actions.ts"))
      .flatMap((path) =>
        readFileSync(path, "utf8")
          .split("\n")
          .map((line, i) => [line, i] as const)
          .filter(([line]) => WRITE.test(line))
          .map(([line, i]) => `${relative(SRC, path)}:${i + 1}: ${line.trim()}`),
      );
    expect(writers).toEqual([]);
  });

  it("the regex would catch a write", () => {
    expect(WRITE.test("store.scene.value = next;")).toBe(true);
    expect(WRITE.test("store.settings.value = { ...s };")).toBe(true);
    expect(WRITE.test("if (store.scene.value === x)")).toBe(false);
  });
});
