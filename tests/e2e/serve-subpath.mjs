// A plain static file server (sirv, not Vite) that serves dist/ under a sub-path only, as a
// course site would host the lab. Used by static.spec.ts through playwright.config.ts.
import { createServer } from "node:http";
import sirv from "sirv";

const [port, prefix] = [Number(process.argv[2]), process.argv[3]];
const files = sirv("dist", { dev: false, etag: true });
createServer((req, res) => {
  if (!req.url?.startsWith(prefix)) {
    res.statusCode = 404;
    return res.end("not here");
  }
  req.url = req.url.slice(prefix.length - 1);
  files(req, res, () => {
    res.statusCode = 404;
    res.end("not found");
  });
}).listen(port, "127.0.0.1");
