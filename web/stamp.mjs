// Writes build-stamp.json into the bundle: a SHA-256 over the sources the bundle is built from.
// tests/python/test_web_bundle.py recomputes it and fails when the committed bundle is stale.
// Hash: for each file in SOURCES (sorted, '/'-separated, relative to web/): path, NUL, bytes, NUL.
import { createHash } from "node:crypto";
import { readFileSync, readdirSync, statSync, writeFileSync } from "node:fs";
import { join, relative } from "node:path";

const here = new URL(".", import.meta.url).pathname;
function walk(dir) {
  return readdirSync(dir).flatMap((n) => {
    const p = join(dir, n);
    return statSync(p).isDirectory() ? walk(p) : [p];
  });
}
const files = [...walk(join(here, "src")), ...["index.html", "package-lock.json", "vite.config.ts", "tsconfig.json"].map((f) => join(here, f))]
  .map((p) => relative(here, p).split("\\").join("/"))
  .sort();
const h = createHash("sha256");
for (const f of files) {
  h.update(f);
  h.update("\0");
  h.update(readFileSync(join(here, f)));
  h.update("\0");
}
const out = join(here, "../python/gustlab/server/static/build-stamp.json");
writeFileSync(out, JSON.stringify({ sources_sha256: h.digest("hex"), files }, null, 1) + "\n");
console.log(`stamp: ${out}`);
