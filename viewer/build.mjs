// Bundles the replay viewer (src/main.js, three.js) into one script for an inline <script>:
// `node build.mjs OUTFILE`. CMake runs it at build time from the installed npm packages.
import { build } from 'esbuild';
import { readFileSync } from 'node:fs';

const outfile = process.argv[2];
if (!outfile) {
  console.error('usage: node build.mjs OUTFILE');
  process.exit(2);
}
await build({
  entryPoints: [new URL('./src/main.js', import.meta.url).pathname],
  bundle: true,
  minify: true,
  format: 'iife',
  target: 'es2020',
  legalComments: 'eof',
  outfile,
  logLevel: 'warning',
});
// The page inlines the script: the text must not close its element.
if (/<\/script/i.test(readFileSync(outfile, 'utf8'))) {
  console.error(`${outfile}: the bundle contains "</script"`);
  process.exit(1);
}
