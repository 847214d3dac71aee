// `servowalk view` end to end: runs, their replay pages opened in Debian's Chromium (driven by
// npm's puppeteer-core), the robot as drawn against log.csv. Usage:
//   node replay_test.mjs SERVOWALK_BINARY SOURCE_DIR
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync, spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, existsSync } from 'node:fs';
import { createRequire } from 'node:module';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

const [binary, source] = process.argv.slice(2);
const require = createRequire(join(source, 'viewer', 'package.json'));
const puppeteer = require('puppeteer-core');
const scratch = mkdtempSync(join(tmpdir(), 'servowalk-replay-'));
const CHROMIUM_FLAGS = ['--headless', '--no-sandbox', '--disable-gpu', '--enable-unsafe-swiftshader',
  '--disable-quic', '--no-first-run', '--disable-background-networking', '--disable-component-update',
  '--disable-sync'];
const MILLIMETRE = 1e-3;

function run(name, scenario, overrides) {
  const out = join(scratch, name);
  const args = ['run', join(source, 'scenarios', scenario), '--out', out, '--set', 'outputs.progress=false'];
  for (const override of overrides) {
    args.push('--set', override);
  }
  const result = spawnSync(binary, args, { encoding: 'utf8' });
  assert.ok(result.status === 0 || result.status === 1, `${scenario}: exit ${result.status}: ${result.stderr}`);
  return out;
}

// log.csv by column; an empty field is NaN.
function readLog(dir) {
  const [header, ...lines] = readFileSync(join(dir, 'log.csv'), 'utf8').trim().split('\n');
  const names = header.split(',');
  const columns = Object.fromEntries(names.map((name) => [name, []]));
  for (const line of lines) {
    line.split(',').forEach((field, i) => columns[names[i]].push(field === '' ? NaN : Number(field)));
  }
  return columns;
}

// Opens DIR/replay.html; collects the console's errors, the page's exceptions and any request
// that leaves the page's own file.
async function open(browser, dir) {
  const page = await browser.newPage();
  await page.setViewport({ width: 1200, height: 700 });
  const problems = [];
  page.on('console', (message) => {
    if (message.type() === 'error') {
      problems.push(`console error: ${message.text()}`);
    }
  });
  page.on('pageerror', (error) => problems.push(`page error: ${error.message}`));
  page.on('request', (request) => {
    const url = request.url();
    if (!url.startsWith('file:') && !url.startsWith('data:')) {
      problems.push(`request: ${url}`);
    }
  });
  await page.goto(`file://${join(dir, 'replay.html')}`);
  await page.waitForFunction(() => window.servowalkReplay?.ready === true, { timeout: 60000 });
  return { page, problems };
}

// The drawn pose at the log's tick `row` against the log: the soles, the palms and the base.
async function expectPoseOfTick(page, log, row) {
  const drawn = await page.evaluate((t) => {
    const replay = window.servowalkReplay;
    replay.seek(t);
    return {
      tick: replay.tick(),
      left_sole: replay.sitePosition('left_sole'),
      right_sole: replay.sitePosition('right_sole'),
      left_hand: replay.sitePosition('left_palm'),
      right_hand: replay.sitePosition('right_palm'),
      base: replay.bodyPosition('base_link'),
    };
  }, log.time[row]);
  assert.equal(drawn.tick, row, `seek(${log.time[row]})`);
  const expected = {
    left_sole: ['left_sole_x', 'left_sole_y', 'left_sole_z'],
    right_sole: ['right_sole_x', 'right_sole_y', 'right_sole_z'],
    left_hand: ['left_hand_x', 'left_hand_y', 'left_hand_z'],
    right_hand: ['right_hand_x', 'right_hand_y', 'right_hand_z'],
    base: ['q_base_x', 'q_base_y', 'q_base_z'],
  };
  for (const [name, columns] of Object.entries(expected)) {
    const distance = Math.hypot(...columns.map((column, i) => drawn[name][i] - log[column][row]));
    assert.ok(distance < MILLIMETRE, `t = ${log.time[row]} s: ${name} drawn ${distance * 1e3} mm from log.csv`);
  }
}

let browser;
let mission;
let jvrc;
before(async () => {
  // A walk toward the target seen through the head camera, its frames saved; a robot with
  // meshes and mimic joints.
  mission = run('mission', 'mission.yaml', ['duration=5', 'perception.image.save_every=10',
    'outputs.video=false', 'outputs.screenshots=false']);
  jvrc = run('jvrc1like', 'walk_forward.yaml', ['robot=../robots/jvrc1like/module.yaml', 'duration=2.5']);
  for (const dir of [mission, jvrc]) {
    const printed = execFileSync(binary, ['view', dir], { encoding: 'utf8' });
    assert.match(printed, /^servowalk view: \d+ ticks, \d+ footsteps, \d+ head camera frames -> .*replay\.html\n$/);
  }
  browser = await puppeteer.launch({ executablePath: '/usr/bin/chromium', args: CHROMIUM_FLAGS });
});

after(async () => {
  await browser?.close();
  rmSync(scratch, { recursive: true, force: true });
});

test('the page loads alone, and the robot is drawn where log.csv has it', async () => {
  for (const dir of [mission, jvrc]) {
    const log = readLog(dir);
    const { page, problems } = await open(browser, dir);
    const ticks = log.time.length;
    assert.equal(await page.evaluate(() => window.servowalkReplay.ticks), ticks);
    for (const row of [0, 1, Math.floor(ticks / 3), Math.floor(ticks / 2) + 7, ticks - 1]) {
      await expectPoseOfTick(page, log, row);
    }
    assert.deepEqual(problems, []);
    await page.close();
  }
});

test('the head camera shows the last frame captured before the replay time', async () => {
  const captures = readFileSync(join(mission, 'perception.csv'), 'utf8').trim().split('\n').slice(1)
    .map((line) => line.split(',').map(Number))
    .filter(([index]) => existsSync(join(mission, 'frames', `frame_${String(index).padStart(6, '0')}.png`)))
    .map(([, stamp]) => stamp);
  assert.ok(captures.length >= 5, `${captures.length} saved frames`);
  const { page, problems } = await open(browser, mission);
  for (const t of [captures[1], (captures[2] + captures[3]) / 2, 4.0]) {
    const shown = await page.evaluate((time) => {
      window.servowalkReplay.seek(time);
      return [window.servowalkReplay.cameraFrameTime(), document.getElementById('camera-frame').src.slice(0, 22)];
    }, t);
    const expected = Math.max(...captures.filter((stamp) => stamp <= t));
    assert.equal(shown[0], expected, `at ${t} s`);
    assert.equal(shown[1], 'data:image/png;base64,');
  }
  assert.deepEqual(problems, []);
  await page.close();
});

test('playing advances the replay at real time and stops at the end', async () => {
  const { page, problems } = await open(browser, mission);
  const [advanced, elapsed] = await page.evaluate(async () => {
    const replay = window.servowalkReplay;
    replay.seek(0.5);
    replay.play();
    await new Promise((resolve) => requestAnimationFrame(resolve));
    const t0 = replay.time();
    const p0 = performance.now();
    await new Promise((resolve) => setTimeout(resolve, 1000));
    await new Promise((resolve) => requestAnimationFrame(resolve));
    return [replay.time() - t0, (performance.now() - p0) / 1000];
  });
  // One animation frame of slack at each end.
  assert.ok(Math.abs(advanced - elapsed) < 0.1, `${advanced} s of replay in ${elapsed} s`);
  const ended = await page.evaluate(async () => {
    const replay = window.servowalkReplay;
    replay.seek(replay.duration - 0.05);
    replay.play();
    await new Promise((resolve) => setTimeout(resolve, 400));
    return [replay.playing(), replay.time(), replay.duration];
  });
  assert.deepEqual(ended, [false, ended[2], ended[2]]);
  assert.deepEqual(problems, []);
  await page.close();
});

test('a directory without a run is one line on stderr and exit 2', () => {
  for (const dir of [join(scratch, 'nothing'), source]) {
    const result = spawnSync(binary, ['view', dir], { encoding: 'utf8' });
    assert.equal(result.status, 2);
    assert.equal(result.stderr.trim().split('\n').length, 1, result.stderr);
    assert.match(result.stderr, /summary\.json/);
  }
});
