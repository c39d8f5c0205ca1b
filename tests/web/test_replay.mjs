// The browser replay draws an episode and ends with its map: web/serve.mjs serves an episode
// folder written with hire_explore --replay, headless Chromium (Debian's) opens the page, and
//  - the page logs no error and raises no exception;
//  - at mid-mission the canvas draws (a share of its pixels differs from the background), and the
//    screenshot is written;
//  - the occupied voxels drawn at the end equal summary.json's occupied_voxels, at mid-mission
//    equal the sum of the replay's changes up to that frame, and again at the end after seeking
//    back to the start (undoing every frame) and forward;
//  - Play advances the replay's clock.
//
//   node tests/web/test_replay.mjs EPISODE_DIR SCREENSHOT.png
import { spawn } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { createRequire } from 'node:module';

const root = join(dirname(fileURLToPath(import.meta.url)), '..', '..');
const require = createRequire(join(root, 'web', 'package.json'));
const { chromium } = require('playwright-core');

const [dir, screenshot] = process.argv.slice(2);
if (!dir || !screenshot) {
  console.error('usage: node tests/web/test_replay.mjs EPISODE_DIR SCREENSHOT.png');
  process.exit(2);
}
const failures = [];
const check = (ok, what) => {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
  if (!ok) failures.push(what);
};

const summary = JSON.parse(readFileSync(join(dir, 'summary.json'), 'utf8'));
const replay = JSON.parse(readFileSync(join(dir, 'replay.json'), 'utf8'));

/// The server's address: the first line it prints.
function startServer() {
  const server = spawn(process.execPath, [join(root, 'web', 'serve.mjs'), dir, '--port', '0'],
                       { stdio: ['ignore', 'pipe', 'inherit'] });
  return new Promise((resolveUrl, reject) => {
    server.stdout.once('data', (d) => resolveUrl({ server, url: String(d).trim() }));
    server.once('exit', (code) => reject(new Error(`web/serve.mjs exited with ${code}`)));
  });
}

const { server, url } = await startServer();
const browser = await chromium.launch({
  executablePath: process.env.HIRE_CHROMIUM ?? '/usr/bin/chromium',
  args: ['--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--no-sandbox'],
});
try {
  const page = await browser.newPage({ viewport: { width: 1200, height: 760 } });
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto(url);
  await page.waitForFunction(() => window.hireReplay?.ready, null, { timeout: 60000 });

  const duration = await page.evaluate(() => window.hireReplay.duration);
  const mid = duration / 2;
  let k = 0, midCount = 0;
  for (; k < replay.frames.length && replay.frames[k].t <= mid; ++k)
    midCount += replay.frames[k].add.length - replay.frames[k].del.length;
  await page.evaluate((t) => window.hireReplay.seek(t), mid);
  const drawn = await page.evaluate(() => window.hireReplay.drawnPixels());
  check(drawn.drawn > 0.02 * drawn.total,
        `mid-mission canvas draws: ${drawn.drawn} of ${drawn.total} pixels not background`);
  check(await page.evaluate(() => window.hireReplay.occupiedVoxels()) === midCount,
        `mid-mission occupied voxels = the replay's changes to ${mid.toFixed(1)} s (${midCount})`);
  await page.screenshot({ path: screenshot });

  const atEnd = async () => {
    await page.evaluate((t) => window.hireReplay.seek(t), duration);
    return page.evaluate(() => window.hireReplay.occupiedVoxels());
  };
  const end = await atEnd();
  check(end === summary.occupied_voxels,
        `end: ${end} occupied voxels drawn, summary.json occupied_voxels ${summary.occupied_voxels}`);
  await page.evaluate(() => window.hireReplay.seek(0));
  const again = await atEnd();
  check(again === end, `end after seeking back to 0 and forward: ${again}`);
  // Playback: Play from the start advances the clock (and, with the check below, logs no error).
  await page.evaluate(() => window.hireReplay.seek(0));
  await page.click('#play');
  await page.waitForTimeout(1500);
  await page.click('#play');
  const played = await page.evaluate(() => Number(document.getElementById('time').value));
  check(played > 0, `Play advances the replay: ${played.toFixed(1)} s after 1.5 s`);
  check(errors.length === 0, `no page errors${errors.length ? ': ' + errors.join(' | ') : ''}`);
} finally {
  await browser.close();
  server.kill();
}
process.exit(failures.length === 0 ? 0 : 1);
