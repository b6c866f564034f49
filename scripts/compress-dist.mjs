// Build step after `vite build`: write a .br and a .gz beside every compressible file in dist/
// (the Pyodide runtime and its wasm, the app's JS and CSS, the solver's .py files), so a static
// server that serves precompressed files (sirv with brotli/gzip, nginx gzip_static/brotli_static)
// sends a third of the bytes without compressing on each request. Skips files that do not
// shrink by 10 % (fonts, the zip-compressed numpy wheel, images).
import { readdirSync, readFileSync, statSync, writeFileSync } from "node:fs";
import { join } from "node:path";
import { brotliCompressSync, constants, gzipSync } from "node:zlib";

const root = process.argv[2] ?? "dist";
const COMPRESSIBLE = /\.(m?js|css|html|json|wasm|py|zip|svg|txt|bin)$/;

function* files(dir) {
  for (const name of readdirSync(dir)) {
    const path = join(dir, name);
    if (statSync(path).isDirectory()) yield* files(path);
    else if (COMPRESSIBLE.test(name)) yield path;
  }
}

let before = 0;
let after = 0;
for (const path of files(root)) {
  const data = readFileSync(path);
  // Brotli quality 9: within ~3 % of quality 11 at a fraction of the build time on 2 cores.
  const br = brotliCompressSync(data, {
    params: { [constants.BROTLI_PARAM_QUALITY]: 9, [constants.BROTLI_PARAM_SIZE_HINT]: data.length },
  });
  if (br.length > 0.9 * data.length) continue;
  writeFileSync(`${path}.br`, br);
  writeFileSync(`${path}.gz`, gzipSync(data, { level: 9 }));
  before += data.length;
  after += br.length;
}
const mb = (n) => (n / 1e6).toFixed(1);
console.log(`compress-dist: ${mb(before)} MB → ${mb(after)} MB brotli (.br and .gz written beside the files)`);
