// Reads KTX2 files with ktx-parse (npm, the Khronos-listed JavaScript
// reader, independent of noisegen) and prints what it found as JSON, one
// object per file, for engine_outputs_test.py to compare with its own parse.
// Run with NODE_PATH naming a node_modules folder that holds ktx-parse.
import { createRequire } from 'module';
import { readFileSync } from 'fs';
import { pathToFileURL } from 'url';
import path from 'path';

const require = createRequire(import.meta.url);
const where = require.resolve('ktx-parse', { paths: (process.env.NODE_PATH || '').split(path.delimiter) });
const { read } = await import(pathToFileURL(where).href);
const out = [];
for (const file of process.argv.slice(2)) {
  const texture = read(new Uint8Array(readFileSync(file)));
  const dfd = texture.dataFormatDescriptor[0];
  out.push({
    vkFormat: texture.vkFormat, width: texture.pixelWidth, height: texture.pixelHeight,
    depth: texture.pixelDepth, levels: texture.levels.length,
    bytes: texture.levels[0].levelData.byteLength, transfer: dfd.transferFunction,
    samples: dfd.samples.length, keys: Object.keys(texture.keyValue).sort(),
  });
}
console.log(JSON.stringify(out));
