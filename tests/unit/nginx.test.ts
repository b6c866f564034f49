// README's nginx configuration, run by a real nginx where one is installed (skipped otherwise):
// dist/ under /raytri/ gets application/wasm, the precompressed files and the cache and policy
// headers that public/_headers gives the other hosts.
import { spawn, spawnSync } from "node:child_process";
import { existsSync, mkdtempSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join, resolve } from "node:path";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { headersFor, parseHeadersFile } from "../../scripts/serve-hosted.mjs";
import { readFileSync } from "node:fs";

const nginx = ["/usr/sbin/nginx", "/usr/local/sbin/nginx"].find((p) => existsSync(p));
const brotli = "/usr/lib/nginx/modules/ngx_http_brotli_static_module.so";
const ready = nginx && existsSync("dist/index.html");
const PORT = Number(process.env.E2E_PORT ?? 4173) + 3;

/** README's block, with the lab's folder pointed at this checkout's dist/. */
function readmeConfig(): { http: string; location: string } {
  const block = /```nginx\n([\s\S]*?)```/.exec(readFileSync("README.md", "utf8"))![1]!;
  const [http, location] = block.split("# In server { }:");
  return { http: http!, location: location!.replace("/srv/raytri/dist/", `${resolve("dist")}/`) };
}

describe.skipIf(!ready)("README's nginx configuration", () => {
  const dir = mkdtempSync(join(tmpdir(), "raytri-nginx-"));
  let stop = () => {};
  beforeAll(async () => {
    const { http, location } = readmeConfig();
    const conf = `${existsSync(brotli) ? `load_module ${brotli};` : ""}
daemon off; pid ${dir}/nginx.pid; error_log ${dir}/error.log; worker_processes 1;
events {}
http {
  include /etc/nginx/mime.types; access_log off;
  client_body_temp_path ${dir}; proxy_temp_path ${dir}; fastcgi_temp_path ${dir}; uwsgi_temp_path ${dir}; scgi_temp_path ${dir};
  ${http}
  server { listen 127.0.0.1:${PORT}; ${location} }
}`;
    writeFileSync(join(dir, "nginx.conf"), existsSync(brotli) ? conf : conf.replace("brotli_static on;", ""));
    expect(spawnSync(nginx!, ["-t", "-p", dir, "-c", join(dir, "nginx.conf")], { encoding: "utf8" }).status).toBe(0);
    const child = spawn(nginx!, ["-p", dir, "-c", join(dir, "nginx.conf")], { stdio: "ignore" });
    stop = () => child.kill();
    for (let i = 0; i < 50; i++) {
      if (
        await fetch(`http://127.0.0.1:${PORT}/raytri/`).then(
          () => true,
          () => false,
        )
      )
        break;
      await new Promise((r) => setTimeout(r, 100));
    }
  });
  afterAll(() => stop());

  const get = (path: string) =>
    fetch(`http://127.0.0.1:${PORT}/raytri/${path}`, { headers: { "Accept-Encoding": "br, gzip" } });

  it("serves the cache rules and the policy of public/_headers", async () => {
    const rules = parseHeadersFile(readFileSync("public/_headers", "utf8"));
    const entry = /assets\/index-[^"]+\.js/.exec(readFileSync("dist/index.html", "utf8"))![0];
    for (const path of ["", "index.html", entry, "sw.js", "pyodide/pyodide.asm.wasm", "pyodide/snapshot.bin"]) {
      const response = await get(path);
      expect(response.status, path).toBe(200);
      const want = headersFor(rules, `/${path}`);
      expect(response.headers.get("cache-control"), path).toBe(want["Cache-Control"]);
      // nginx's map also puts the policy on the other files, where it is harmless.
      if (want["Content-Security-Policy"])
        expect(response.headers.get("content-security-policy"), path).toBe(want["Content-Security-Policy"]);
    }
    expect((await get("embed-example.html")).headers.get("content-security-policy")).toBeNull();
  });

  it("sends application/wasm and the precompressed files", async () => {
    const wasm = await get("pyodide/pyodide.asm.wasm");
    expect(wasm.headers.get("content-type")).toBe("application/wasm");
    // fetch decodes the body; the encoding header says which file was sent.
    expect(wasm.headers.get("content-encoding")).toBe(existsSync(brotli) ? "br" : "gzip");
    const bytes = new Uint8Array(await wasm.arrayBuffer());
    expect([...bytes.slice(0, 4)]).toEqual([0, 0x61, 0x73, 0x6d]);
  });
});
