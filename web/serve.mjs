// Serves the browser replay of one episode folder on localhost (scripts/view, docs/replay.md).
//
//   node web/serve.mjs EPISODE_DIR [--port N]   (N = 0: any free port; default 8765)
//
// The page (web/replay), three.js from web/node_modules, and the folder's replay.json and
// summary.json; nothing else of the folder or the machine. Prints the address once listening.
import { createServer } from 'node:http';
import { readFile, stat } from 'node:fs/promises';
import { dirname, extname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const types = { '.html': 'text/html', '.js': 'text/javascript', '.json': 'application/json',
                '.css': 'text/css' };

function fail(message) {
  console.error(`scripts/view: ${message}`);
  process.exit(2);
}

function parseArgs(argv) {
  let dir = null, port = 8765;
  for (let i = 0; i < argv.length; ++i) {
    if (argv[i] === '--port') {
      port = Number(argv[++i]);
      if (!Number.isInteger(port) || port < 0 || port > 65535)
        fail(`--port must be an integer in [0, 65535] (got '${argv[i]}')`);
    } else if (dir === null) dir = argv[i];
    else fail(`unexpected argument '${argv[i]}'`);
  }
  if (dir === null) fail('usage: scripts/view EPISODE_DIR [--port N]');
  return { dir: resolve(dir), port };
}

/// URL path -> file: the page's own files, three.js, and the episode's two files.
function route(urlPath, dir) {
  if (urlPath === '/' || urlPath === '/index.html') return join(here, 'replay', 'index.html');
  if (urlPath === '/replay.js') return join(here, 'replay', 'replay.js');
  if (urlPath === '/episode/replay.json') return join(dir, 'replay.json');
  if (urlPath === '/episode/summary.json') return join(dir, 'summary.json');
  const three = urlPath.match(/^\/three\/((build|examples\/jsm)\/[A-Za-z0-9_\/.-]+\.js)$/);
  if (three && !three[1].includes('..')) return join(here, 'node_modules', 'three', three[1]);
  return null;
}

const { dir, port } = parseArgs(process.argv.slice(2));
try {
  await stat(join(dir, 'replay.json'));
} catch {
  fail(`${join(dir, 'replay.json')} not found: run hire_explore --out ${dir} --replay first`);
}
try {
  await stat(join(here, 'node_modules', 'three', 'build', 'three.module.js'));
} catch {
  fail(`three.js is not installed in ${join(here, 'node_modules')}: run npm ci --prefix ${here}`);
}

const server = createServer(async (req, res) => {
  const file = route(new URL(req.url, 'http://localhost').pathname, dir);
  if (file === null) {
    res.writeHead(404).end('not found');
    return;
  }
  try {
    const body = await readFile(file);
    res.writeHead(200, { 'Content-Type': types[extname(file)] ?? 'application/octet-stream' });
    res.end(body);
  } catch {
    res.writeHead(404).end('not found');
  }
});
server.on('error', (e) => fail(`cannot listen on port ${port}: ${e.message}`));
server.listen(port, '127.0.0.1', () => {
  console.log(`http://127.0.0.1:${server.address().port}/`);
});
