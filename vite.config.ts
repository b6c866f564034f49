import { defineConfig } from "vitest/config";
import { fileURLToPath } from "node:url";
import { VitePWA } from "vite-plugin-pwa";
import type { Plugin } from "vite";

const root = fileURLToPath(new URL(".", import.meta.url));
// A build's version marker (scripts/build-version.mjs sets it to make two distinct builds for the
// update tests): a <meta name="raytri-build"> in index.html and a banner in every chunk, so every
// hashed file name changes too. Unset: no marker, the build is byte-for-byte reproducible.
const BUILD_ID = process.env.RAYTRI_BUILD ?? "";
const buildMarker: Plugin = {
  name: "raytri-build-marker",
  transformIndexHtml: () => (BUILD_ID ? [{ tag: "meta", attrs: { name: "raytri-build", content: BUILD_ID } }] : []),
};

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
    rolldownOptions: BUILD_ID ? { output: { postBanner: `/* raytri-lab build ${BUILD_ID} */` } } : {},
  },
  worker: { format: "es" },
  plugins: [
    buildMarker,
    // Offline after one visit: Workbox precaches the whole build, the Pyodide runtime and the
    // numpy wheel included. A new build has new revisions, so its service worker replaces the
    // old cache; "prompt" waits for the page's "Reload" (web/src/offline) instead of reloading.
    VitePWA({
      registerType: "prompt",
      injectRegister: false,
      includeManifestIcons: false, // public/icons is globbed below already
      manifest: {
        name: "Ray–Triangle Lab",
        short_name: "Ray–Triangle",
        description: "Where a ray crosses a triangle: barycentric coordinates and one 3×3 solve, live.",
        start_url: "./",
        scope: "./",
        display: "standalone",
        background_color: "#f8fafc",
        theme_color: "#0f172a",
        icons: [
          { src: "icons/icon-192.png", sizes: "192x192", type: "image/png" },
          { src: "icons/icon-512.png", sizes: "512x512", type: "image/png" },
          { src: "icons/icon-512-maskable.png", sizes: "512x512", type: "image/png", purpose: "maskable" },
          { src: "icons/icon.svg", sizes: "any", type: "image/svg+xml" },
        ],
      },
      workbox: {
        globPatterns: ["**/*.{html,js,mjs,css,py,wasm,whl,zip,json,svg,png,woff2,webmanifest}"],
        // Not the start-up snapshots (*.bin, 31 and 43 MB), so not what only the numpy snapshot
        // uses either (its metadata and numpy's side modules, which the wheel holds anyway):
        // precaching the image would add ~8 MB brotli to every first visit (Workbox downloads its
        // own revisioned copy) to save ~2 s on a start without network, which boots from the
        // precached runtime and wheel instead.
        globIgnores: ["**/node_modules/**", "pyodide/numpy-so/**", "pyodide/numpy-snapshot.json"],
        // pyodide.asm.wasm is about 10 MB; the numpy wheel about 3 MB.
        maximumFileSizeToCacheInBytes: 32 * 1024 * 1024,
        cleanupOutdatedCaches: true,
        // Keeps the previous build's hashed files for tabs still running it (public/sw-keep.js).
        importScripts: ["sw-keep.js"],
        navigateFallbackDenylist: [/embed-example\.html$/],
      },
    }),
  ],
  // Pyodide is loaded from public/pyodide at run time, not pre-bundled.
  optimizeDeps: { exclude: ["pyodide"] },
  server: { fs: { allow: [root] } },
  test: {
    root,
    include: ["tests/unit/**/*.test.ts"],
    environment: "node",
    // Generous: these machines are shared, and a busy one must not fail a correct test.
    testTimeout: 30_000,
  },
});
