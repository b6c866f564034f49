// dist/ as a static host serves it when set up as README's "Hosting it" says: under a sub-path,
// the precompressed .br/.gz files, application/wasm, and the headers of public/_headers (the
// same file Netlify and Cloudflare Pages read). The root can be swapped while it runs, as a
// deployment does (tests/e2e/hosting.spec.ts).
//   node scripts/serve-hosted.mjs [dir] [sub-path] [port]   → e.g. dist /raytri/ 8080
import { readFileSync } from "node:fs";
import { createServer } from "node:http";
import { resolve } from "node:path";
import { fileURLToPath } from "node:url";
import sirv from "sirv";

const HEADERS_FILE = fileURLToPath(new URL("../public/_headers", import.meta.url));

/**
 * The rules of a `_headers` file: a path pattern (`*` matches anything, `/` included) on its own
 * line, then its headers indented as `Name: value`; `#` starts a comment.
 *
 * @param {string} text
 * @returns {{ pattern: string, headers: [string, string][] }[]}
 */
export function parseHeadersFile(text) {
  const rules = [];
  for (const line of text.split("\n")) {
    if (!line.trim() || line.trim().startsWith("#")) continue;
    if (!/^\s/.test(line)) rules.push({ pattern: line.trim(), headers: [] });
    else {
      const colon = line.indexOf(":");
      const rule = rules.at(-1);
      if (colon > 0 && rule) rule.headers.push([line.slice(0, colon).trim(), line.slice(colon + 1).trim()]);
    }
  }
  return rules;
}

/** The headers every matching rule gives `path` (a path from the app's root, e.g. /assets/x.js). */
export function headersFor(rules, path) {
  const out = {};
  for (const { pattern, headers } of rules) {
    const re = new RegExp(
      `^${pattern
        .split("*")
        .map((p) => p.replace(/[.+?^${}()|[\]\\]/g, "\\$&"))
        .join(".*")}$`,
    );
    if (re.test(path)) for (const [name, value] of headers) out[name] = value;
  }
  return out;
}

/**
 * @param {{ root?: string, prefix?: string, port?: number, headersFile?: string }} [options]
 * @returns {Promise<{ url: string, setRoot: (dir: string) => void, close: () => Promise<void> }>}
 */
export async function serveHosted({ root = "dist", prefix = "/", port = 0, headersFile = HEADERS_FILE } = {}) {
  const rules = parseHeadersFile(readFileSync(headersFile, "utf8"));
  const open = (dir) => sirv(resolve(dir), { dev: false, etag: true, brotli: true, gzip: true });
  let files = open(root);
  const server = createServer((req, res) => {
    const url = req.url ?? "/";
    if (!url.startsWith(prefix)) {
      res.statusCode = 404;
      return res.end("not here");
    }
    req.url = url.slice(prefix.length - 1);
    for (const [name, value] of Object.entries(headersFor(rules, req.url.split("?")[0]))) res.setHeader(name, value);
    files(req, res, () => {
      res.statusCode = 404;
      res.end("not found");
    });
  });
  await new Promise((done) => server.listen(port, "127.0.0.1", () => done(undefined)));
  const address = /** @type {import("node:net").AddressInfo} */ (server.address());
  return {
    url: `http://127.0.0.1:${address.port}${prefix}`,
    setRoot: (dir) => (files = open(dir)),
    close: () =>
      new Promise((done) => {
        server.closeAllConnections();
        server.close(() => done(undefined));
      }),
  };
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const [dir = "dist", prefix = "/raytri/", port = "8080"] = process.argv.slice(2);
  const { url } = await serveHosted({ root: dir, prefix, port: Number(port) });
  console.log(`serving ${dir} at ${url}`);
}
