// SCORM packages of the built site, for an LMS's grade book (Moodle, Canvas, Blackboard, Open edX):
// a zip of dist/ with imsmanifest.xml at its root, launching index.html?scorm=1&questions=…&pass=…
// (README, "In a course's grade book"). `npm run build:scorm` builds dist/ first; this script
// only zips what is there, so a test can package an existing build in seconds.
//   node scripts/build-scorm.mjs [--dist dist] [--out dist-scorm] [--questions 10] [--pass 0.8]
//                                [--cases clean-hit,miss-u,…] [--version 1.2|2004|both] [--title …]
import { existsSync, mkdirSync, readdirSync, readFileSync, statSync, writeFileSync } from "node:fs";
import { join, relative, sep } from "node:path";
import { fileURLToPath } from "node:url";
import { parseArgs } from "node:util";
import { zipSync } from "fflate";
import { launchParameters, manifest } from "./scorm-manifest.mjs";

/** Not for an LMS: the host's precompressed copies and header file, the example course page. */
const LEFT_OUT = /(\.br|\.gz)$|^_headers$|^embed-example\.html$/;
/** Already compressed: stored as they are. */
const STORED = /\.(png|jpe?g|webp|woff2?|whl)$/;
/** Every entry gets this date, so the same build makes the same zip. */
const MTIME = new Date("2026-01-01T00:00:00Z");

function* walk(root, dir = root) {
  for (const name of readdirSync(dir).sort()) {
    const path = join(dir, name);
    if (statSync(path).isDirectory()) yield* walk(root, path);
    else if (!LEFT_OUT.test(name)) yield relative(root, path).split(sep).join("/");
  }
}

/**
 * Zips `dist` into one package per SCORM version; returns the zips' paths.
 * @param {{ dist?: string, out?: string, questions?: number, pass?: number, cases?: string[],
 *   versions?: ("1.2" | "2004")[], title?: string }} [options]
 */
export function buildScorm({
  dist = "dist",
  out = "dist-scorm",
  questions,
  pass = 0.8,
  cases,
  versions = ["1.2", "2004"],
  title = "Ray–Triangle Lab: predict, then check",
} = {}) {
  if (!existsSync(join(dist, "index.html"))) throw new Error(`${dist}/index.html is missing: run npm run build first`);
  const parameters = launchParameters({ questions, pass, cases });
  const files = [...walk(dist)];
  /** @type {Record<string, [Uint8Array, { level: 0 | 6 }]>} */
  const entries = {};
  for (const file of files) entries[file] = [readFileSync(join(dist, file)), { level: STORED.test(file) ? 0 : 6 }];
  mkdirSync(out, { recursive: true });
  const written = [];
  for (const version of versions) {
    const xml = manifest({ version, title, parameters, pass, files });
    const zip = zipSync(
      { "imsmanifest.xml": [new TextEncoder().encode(xml), { level: 6 }], ...entries },
      { mtime: MTIME },
    );
    const path = join(out, `raytri-lab-scorm${version.replace(".", "")}.zip`);
    writeFileSync(path, zip);
    written.push(path);
  }
  return { paths: written, parameters, files: files.length };
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const { values } = parseArgs({
    options: {
      dist: { type: "string", default: "dist" },
      out: { type: "string", default: "dist-scorm" },
      questions: { type: "string" },
      pass: { type: "string", default: "0.8" },
      cases: { type: "string" },
      version: { type: "string", default: "both" },
      title: { type: "string" },
    },
  });
  const versions = values.version === "both" ? ["1.2", "2004"] : [values.version];
  if (!versions.every((v) => v === "1.2" || v === "2004")) throw new Error("--version: 1.2, 2004 or both");
  const started = Date.now();
  const { paths, parameters, files } = buildScorm({
    dist: values.dist,
    out: values.out,
    questions: values.questions === undefined ? undefined : Number(values.questions),
    pass: Number(values.pass),
    cases: values.cases?.split(",").filter(Boolean),
    versions: /** @type {("1.2" | "2004")[]} */ (versions),
    ...(values.title ? { title: values.title } : {}),
  });
  for (const path of paths)
    console.log(`build-scorm: ${path} (${(statSync(path).size / 1e6).toFixed(1)} MB, ${files} files)`);
  console.log(`build-scorm: launches index.html${parameters} (${((Date.now() - started) / 1000).toFixed(1)} s)`);
}
