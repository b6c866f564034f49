// A static server for dist/ as a real host would run it: sirv serving the precompressed
// .br/.gz files the build writes (scripts/compress-dist.mjs), with optional extra headers
// (e.g. a Content-Security-Policy). Used by the benchmark and the CSP page test.
//   node scripts/serve-dist.mjs [port]        → serves dist/ until stopped
import { createServer } from "node:http";
import { fileURLToPath } from "node:url";
import sirv from "sirv";

const DIST = fileURLToPath(new URL("../dist", import.meta.url));

/**
 * @param {{ port?: number, headers?: Record<string, string>, compress?: boolean, root?: string,
 *   pages?: Record<string, string> }} [options] `pages`: extra HTML pages by path (the benchmark's floor page)
 * @returns {Promise<{ url: string, close: () => Promise<void> }>}
 */
export async function serveDist({ port = 0, headers = {}, compress = true, root = DIST, pages = {} } = {}) {
  const files = sirv(root, { dev: false, etag: true, brotli: compress, gzip: compress });
  const server = createServer((req, res) => {
    for (const [name, value] of Object.entries(headers)) res.setHeader(name, value);
    const page = pages[req.url?.split("?")[0] ?? ""];
    if (page !== undefined) {
      res.setHeader("Content-Type", "text/html; charset=utf-8");
      return res.end(page);
    }
    files(req, res, () => {
      res.statusCode = 404;
      res.end("not found");
    });
  });
  await new Promise((resolve) => server.listen(port, "127.0.0.1", () => resolve(undefined)));
  const address = /** @type {import("node:net").AddressInfo} */ (server.address());
  return {
    url: `http://127.0.0.1:${address.port}/`,
    close: () =>
      new Promise((resolve) => {
        server.closeAllConnections();
        server.close(() => resolve(undefined));
      }),
  };
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const { url } = await serveDist({ port: Number(process.argv[2] ?? 0) });
  console.log(`serving dist/ at ${url}`);
}
