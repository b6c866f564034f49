// The host set-up README documents is the one the hosting test serves: the `_headers` block in
// README is public/_headers verbatim, and the rules give each kind of file its headers.
import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { headersFor, parseHeadersFile } from "../../scripts/serve-hosted.mjs";

const file = readFileSync("public/_headers", "utf8");
const rules = parseHeadersFile(file);

describe("public/_headers", () => {
  it("is quoted verbatim in README", () => {
    expect(readFileSync("README.md", "utf8")).toContain("```\n" + file.trimEnd() + "\n```");
  });

  it("hashed assets are immutable; the page, the service worker and Pyodide's files revalidate", () => {
    expect(headersFor(rules, "/assets/editor-Bv7kQiSy.js")["Cache-Control"]).toBe(
      "public, max-age=31536000, immutable",
    );
    for (const path of [
      "/",
      "/index.html",
      "/sw.js",
      "/sw-keep.js",
      "/pyodide/snapshot.bin",
      "/pyodide/pyodide.asm.wasm",
    ])
      expect(headersFor(rules, path)["Cache-Control"], path).toBe("no-cache");
  });

  it("the policy is on the page and the worker's script, not on the embedding example", () => {
    for (const path of ["/", "/index.html", "/assets/worker-DU9ydKV8.js"])
      expect(headersFor(rules, path)["Content-Security-Policy"], path).toContain("'wasm-unsafe-eval'");
    expect(headersFor(rules, "/embed-example.html")["Content-Security-Policy"]).toBeUndefined();
    expect(headersFor(rules, "/embed-example.html")["X-Content-Type-Options"]).toBe("nosniff");
  });

  it("no header is given twice for one path (hosts join duplicates with a comma)", () => {
    for (const path of ["/", "/index.html", "/assets/x.js", "/sw.js", "/pyodide/x", "/icons/a.png"]) {
      const names = rules
        .filter((r) => new RegExp(`^${r.pattern.replace(/[.]/g, "\\.").replace(/\*/g, ".*")}$`).test(path))
        .flatMap((r) => r.headers.map(([name]) => name));
      expect(new Set(names).size, path).toBe(names.length);
    }
  });
});
