// Build the ROC page into the Python package (hil/views/roc_live/static), once, with esbuild:
//
//   cd frontend/roc && npm ci && npm run build
//
// roc.js bundles src/main.js with the OpenBridge web components it imports
// (and Lit); their licence comments go to roc.js.LEGAL.txt. openbridge.css and
// NotoSans.ttf are copied from the package, index.html and roc.css from src/.
// BUILD.json names the versions. No CDN, no network at run time.

import {build} from 'esbuild';
import {copyFileSync, mkdirSync, readFileSync, writeFileSync} from 'node:fs';
import {dirname, join} from 'node:path';
import {fileURLToPath} from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const out = join(here, '..', '..', 'hil', 'views', 'roc_live', 'static');
const ob = join(here, 'node_modules', '@oicl', 'openbridge-webcomponents');
mkdirSync(out, {recursive: true});

await build({
  entryPoints: [join(here, 'src', 'main.js')],
  bundle: true,
  minify: true,
  format: 'esm',
  target: ['es2021'],
  outfile: join(out, 'roc.js'),
  legalComments: 'external',
  logLevel: 'warning',
});

copyFileSync(join(ob, 'dist', 'openbridge.css'), join(out, 'openbridge.css'));
copyFileSync(join(ob, 'dist', 'NotoSans.ttf'), join(out, 'NotoSans.ttf'));
copyFileSync(join(here, 'src', 'index.html'), join(out, 'index.html'));
copyFileSync(join(here, 'src', 'roc.css'), join(out, 'roc.css'));
// the OpenBridge package ships no licence file: the Apache-2.0 text travels with the built page
copyFileSync(join(here, 'LICENSES', 'Apache-2.0.txt'), join(out, 'LICENSE-OpenBridge-Apache-2.0.txt'));

const version = (p) => JSON.parse(readFileSync(join(p, 'package.json'), 'utf8')).version;
writeFileSync(join(out, 'BUILD.json'), JSON.stringify({
  built_by: 'frontend/roc/build.mjs (npm run build)',
  '@oicl/openbridge-webcomponents': version(ob),
  'lit': version(join(here, 'node_modules', 'lit')),
  'esbuild': version(join(here, 'node_modules', 'esbuild')),
  'licence': 'OpenBridge web components: Apache-2.0 (https://www.openbridge.no); Lit: BSD-3-Clause; see roc.js.LEGAL.txt',
}, null, 2) + '\n');
console.log(`built ${out}`);
