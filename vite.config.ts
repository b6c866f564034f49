import { defineConfig } from "vitest/config";
import { fileURLToPath } from "node:url";

const root = fileURLToPath(new URL(".", import.meta.url));

export default defineConfig({
  root: "web",
  // Relative URLs everywhere: the build works from any static server under any sub-path.
  base: "./",
  publicDir: "../public",
  build: {
    outDir: "../dist",
    emptyOutDir: true,
    target: "es2022",
    // Never inline the solver's .py files as data: URLs (the worker fetches them as files), nor
    // fonts: a data: font breaks a strict CSP (font-src 'self', see tests/e2e/csp.spec.ts).
    assetsInlineLimit: (file) => (/\.(py|woff2?|ttf)$/.test(file) ? false : undefined),
  },
  worker: { format: "es" },
  // Pyodide is loaded from public/pyodide at run time, not pre-bundled.
  optimizeDeps: { exclude: ["pyodide"] },
  server: { fs: { allow: [root] } },
  test: {
    root,
    include: ["tests/unit/**/*.test.ts"],
    environment: "node",
  },
});
