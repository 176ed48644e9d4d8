// Builds lib/armbook/static/armbook-live.js, the one classic script of the book's live views:
//   npm ci && node build.mjs          (or: npm run build)
// 1. MuJoCo's single-threaded WebAssembly module, its custom sections (the function names,
//    ~0.8 MB) dropped, into build/mujoco.wasm;
// 2. esbuild bundles src/live.js, three.js and MuJoCo's loader into one IIFE (a classic script:
//    file:// pages cannot import ES modules) with the wasm bytes inside (--loader:.wasm=binary).
// The output depends only on package-lock.json and src/: the same inputs give the same bytes
// (tests/test_live_bundle.py rebuilds it and compares).
import { build } from "esbuild";
import { createHash } from "node:crypto";
import { mkdirSync, readFileSync, writeFileSync } from "node:fs";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";
import { stripCustomSections } from "./strip-wasm.mjs";

const here = dirname(fileURLToPath(import.meta.url));
const out = process.argv[2] || join(here, "..", "lib", "armbook", "static", "armbook-live.js");
const wasm = readFileSync(join(here, "node_modules", "@mujoco", "mujoco", "mujoco.wasm"));
const stripped = stripCustomSections(new Uint8Array(wasm));
mkdirSync(join(here, "build"), { recursive: true });
writeFileSync(join(here, "build", "mujoco.wasm"), stripped.bytes);
const versions = ["@mujoco/mujoco", "three", "esbuild"].map(
  (p) => `${p} ${JSON.parse(readFileSync(join(here, "node_modules", p, "package.json"))).version}`).join(", ");
const result = await build({
  entryPoints: [join(here, "src", "live.js")],
  bundle: true,
  format: "iife",
  platform: "browser",
  target: "es2020",
  minify: true,
  legalComments: "eof",
  loader: { ".wasm": "binary" },
  external: ["module"], // the loader's Node-only branch: never taken in a browser
  logOverride: { "empty-import-meta": "silent" },
  banner: { js: `/* armbook live views: built by web/build.mjs from ${versions}. Do not edit. */` },
  write: false,
  absWorkingDir: here,
});
mkdirSync(dirname(out), { recursive: true });
const bytes = result.outputFiles[0].contents;
writeFileSync(out, bytes);
const sha = createHash("sha256").update(bytes).digest("hex").slice(0, 16);
console.log(`wrote ${out}: ${(bytes.length / 1e6).toFixed(2)} MB (wasm ${(wasm.length / 1e6).toFixed(2)} MB, ` +
  `${(stripped.bytes.length / 1e6).toFixed(2)} MB stripped), sha256 ${sha}`);
