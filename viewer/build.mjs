// Bundles src/viewer.js with three.js into one minified IIFE that `kinediff view` inlines into
// viewer.html: `node build.mjs [OUTFILE]` (default: the committed crates/cli/assets/viewer.bundle.js).
// three.js' MIT licence comment is kept in the bundle (legalComments: 'inline').
import * as esbuild from 'esbuild';

const outfile = process.argv[2] ?? '../crates/cli/assets/viewer.bundle.js';
await esbuild.build({
  entryPoints: ['src/viewer.js'],
  bundle: true,
  format: 'iife',
  minify: true,
  legalComments: 'inline',
  target: 'es2020',
  charset: 'utf8',
  outfile,
  logLevel: 'warning',
});
