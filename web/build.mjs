// Builds the live page into one directory: index.html, style.css, app.js (src/ bundled by
// esbuild), uPlot's stylesheet and ELK's layout worker.
//   node web/build.mjs --modules <dir with node_modules> --out <build>/web
// The packages come from `npm ci` of web/package-lock.json into --modules (CMake does this in
// the build tree); nothing is fetched here.
import { copyFileSync, mkdirSync } from "node:fs";
import { dirname, join, resolve } from "node:path";
import { fileURLToPath, pathToFileURL } from "node:url";

const here = dirname(fileURLToPath(import.meta.url));

function arg(name) {
  const i = process.argv.indexOf(name);
  if (i < 0 || i + 1 >= process.argv.length) {
    console.error(`usage: node build.mjs --modules DIR/node_modules --out DIR (missing ${name})`);
    process.exit(2);
  }
  return resolve(process.argv[i + 1]);
}

const modules = arg("--modules");
const out = arg("--out");
const esbuild = await import(pathToFileURL(join(modules, "esbuild", "lib", "main.js")).href);

mkdirSync(out, { recursive: true });
await esbuild.build({
  entryPoints: [join(here, "src", "app.js")],
  bundle: true,
  format: "esm",
  target: ["es2022"],
  minify: true,
  sourcemap: true,
  legalComments: "linked",
  nodePaths: [modules],
  outfile: join(out, "app.js"),
  logLevel: "warning",
});
copyFileSync(join(here, "index.html"), join(out, "index.html"));
copyFileSync(join(here, "style.css"), join(out, "style.css"));
copyFileSync(join(modules, "uplot", "dist", "uPlot.min.css"), join(out, "uPlot.min.css"));
copyFileSync(join(modules, "elkjs", "lib", "elk-worker.min.js"), join(out, "elk-worker.min.js"));
