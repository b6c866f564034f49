// A complete build (vite build + precompression) into another folder with a version marker,
// for the update tests: two of these are two deployments of different versions.
//   node scripts/build-version.mjs <id> <outDir>
import { spawnSync } from "node:child_process";
import { resolve } from "node:path";

const [id, outDir] = process.argv.slice(2);
if (!id || !outDir) {
  console.error("usage: node scripts/build-version.mjs <id> <outDir>");
  process.exit(2);
}
const out = resolve(outDir);
const env = { ...process.env, RAYTRI_BUILD: id };
for (const [command, args] of [
  ["npx", ["vite", "build", "--outDir", out, "--emptyOutDir", "--logLevel", "error"]],
  [process.execPath, ["scripts/compress-dist.mjs", out]],
]) {
  // Quiet unless it fails (Vite's timing notes on a busy machine are not news).
  const result = spawnSync(command, args, { encoding: "utf8", env });
  if (result.status !== 0) {
    process.stderr.write(result.stdout + result.stderr);
    process.exit(result.status ?? 1);
  }
}
