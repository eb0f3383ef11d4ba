// The operator console in a real browser on the virtual table: the page
// loads without console errors, the ball drawn moves as the simulated ball
// does, the page's controls (opponent, Dribble form, an action game) change
// what the program plays, Iterate Offline
// and Save table work (the saved table loads), a control without the token
// is refused, and a screenshot and the page's update rate go to out/.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, mkdirSync, writeFileSync, rmSync } from 'node:fs';
import { execFileSync } from 'node:child_process';
import path from 'node:path';
import { chromium } from 'playwright-core';
import { startKicker, root, kicker } from './kicker_process.mjs';

const CHROMIUM = process.env.KICKER_CHROMIUM || '/usr/bin/chromium';
const OUT = path.join(root, 'out');
const SAVED = 'out/console_test.table';

let run, base, token, browser, page;
const problems = [];  // console errors and page errors

before(async () => {
  assert.ok(existsSync(kicker), `no kicker binary at ${kicker} (build first)`);
  assert.ok(existsSync(CHROMIUM), `no chromium at ${CHROMIUM}: scripts/setup installs Debian's chromium`);
  mkdirSync(OUT, { recursive: true });
  rmSync(path.join(root, SAVED), { force: true });
  run = startKicker(['virtual-table', '--table', 'assets/tables/blocked_combined_30h.table', '--learn', 'dynamic',
    '--save', 'out/console_test_run.table', '--minutes', '60', '--seed', '4']);
  ({ base, token } = await run.ready);
  browser = await chromium.launch({
    executablePath: CHROMIUM,
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
      '--disable-component-update', '--disable-sync'],
  });
  page = await browser.newPage({ viewport: { width: 1500, height: 1200 } });
  page.on('console', (m) => { if (m.type() === 'error') problems.push(`console: ${m.text()}`); });
  page.on('pageerror', (e) => problems.push(`page: ${e.message}`));
  await page.goto(`${base}/#token=${token}`);
  // the loop plays once the drives are booted
  await page.waitForFunction(() => window.kickerConsole && window.kickerConsole.frames > 10, null, { timeout: 90000 });
});

after(async () => {
  if (browser) await browser.close();
  if (run && run.child.exitCode === null) run.child.kill('SIGTERM');
  if (run) await run.exited;
});

const post = (body, headers = { 'X-Kicker-Token': token }) =>
  fetch(`${base}/api/control`, { method: 'POST', headers: { 'Content-Type': 'application/json', ...headers }, body });
const snapshot = async () => (await fetch(`${base}/api/snapshot`)).json();

test('the page loads with no console errors', async () => {
  assert.match(await page.textContent('#what'), /kicker virtual-table/);
  assert.deepEqual(problems, []);
});

test('the ball drawn moves as the virtual table ball moves', async () => {
  const seen = [];
  for (let i = 0; i < 30; i++) {
    // the true ball the page drew last, and the colour of the canvas where it drew it
    seen.push(await page.evaluate(() => window.kickerConsole.trueBall));
    await new Promise((r) => setTimeout(r, 200));
  }
  const balls = seen.filter(Boolean);
  assert.ok(balls.length >= 20, 'the page drew the true ball');
  const xs = balls.map((b) => b[0]), ys = balls.map((b) => b[1]);
  const spread = Math.max(Math.max(...xs) - Math.min(...xs), Math.max(...ys) - Math.min(...ys));
  assert.ok(spread > 0.02, `the drawn ball moved ${spread} m in 6 s`);
  // and it is the simulated ball: the page's last drawn cycle and the server's agree closely
  const s = await snapshot();
  const drawn = await page.evaluate(() => ({ cycle: window.kickerConsole.lastCycle }));
  assert.ok(Math.abs(s.cycle - drawn.cycle) < 50, `page at cycle ${drawn.cycle}, loop at ${s.cycle}`);
  // the ball is drawn where the page says: yellow pixels at its place
  const pixel = await page.evaluate(() => window.kickerTableView.colourAt(window.kickerConsole.trueBall));
  assert.ok(pixel, 'the page exposes its view');
  assert.ok(pixel[0] > 180 && pixel[1] > 150 && pixel[2] < 120, `pixel at the ball is ${pixel}`);
});

test('a control request without the token is refused and moves nothing', async () => {
  const before = await snapshot();
  for (const headers of [{}, { 'X-Kicker-Token': 'wrong' }, { Authorization: 'Bearer 0000' }]) {
    const res = await post(JSON.stringify({ command: 'pause' }), headers);
    assert.equal(res.status, 401);
    assert.match((await res.json()).error, /token/);
  }
  // malformed requests with the token get 400 and the program plays on
  for (const body of ['', '{', '[]', '{"command":"fly"}', '{"command":"opponent","opponent":"x"}', '\u0000\u00ff',
    '{"command":"game","game":"penalty","rod":"defender","trials":2}', '{"command":"game","game":"touch","rod":"defender","trials":0}',
    '{"command":"dribble","form":"double"}']) {
    const res = await post(body);
    assert.equal(res.status, 400, body);
  }
  await new Promise((r) => setTimeout(r, 500));
  const later = await snapshot();
  assert.equal(later.paused, false);
  assert.ok(later.cycle > before.cycle, 'the loop plays on');
});

test('switching the opponent model from the page changes what the program plays', async () => {
  await page.selectOption('#opponent-select', 'clear');
  await page.click('#opponent-set');
  await page.waitForFunction(() => /opponent: .*"clear"/.test(document.getElementById('answer').textContent));
  await page.waitForFunction(() => document.getElementById('opponent').textContent === 'clear');
  assert.equal((await snapshot()).opponent, 'clear');
  assert.equal(await page.textContent('#dribble-form'), 'combined');
});

// the actions the program chooses among in a state where a dribble may begin
const dribbles = async () => {
  const j = await (await fetch(`${base}/api/state?state=DefenderMiddleKickableStill`)).json();
  return j.actions.map((a) => a.action).filter((a) => a.startsWith('Dribble('));
};

test('switching the Dribble form from the page changes what the program plays', async () => {
  // Combined-Dribble: a dribble names its target only
  const combined = await dribbles();
  assert.ok(combined.length > 0 && combined.every((a) => !a.includes(',')), combined.join(' '));
  await page.selectOption('#dribble-select', 'single');
  await page.click('#dribble-set');
  await page.waitForFunction(() => /dribble: .*"single"/.test(document.getElementById('answer').textContent));
  await page.waitForFunction(() => document.getElementById('dribble-form').textContent === 'single');
  assert.equal((await snapshot()).dribble, 'single');
  // Single-Dribble: the program now chooses among dribbles that name their pass or touch
  const single = await dribbles();
  assert.ok(single.length > 0 && single.every((a) => /^Dribble\(\w+,\w+\)$/.test(a)), single.join(' '));
  const before = await snapshot();
  await new Promise((r) => setTimeout(r, 1000));
  assert.ok((await snapshot()).cycle > before.cycle, 'the loop plays on with the other form');
  // and back to the table's own form
  await page.selectOption('#dribble-select', 'combined');
  await page.click('#dribble-set');
  await page.waitForFunction(() => document.getElementById('dribble-form').textContent === 'combined');
  assert.deepEqual(await dribbles(), combined);
});

test('an action game started from the page plays on the virtual table and shows its counts', async () => {
  await page.selectOption('#game-select', 'lockfast');
  await page.selectOption('#game-rod', 'defender');
  await page.fill('#game-trials', '2');
  await page.click('#game-start');
  await page.waitForFunction(() => /game: .*"started":true/.test(document.getElementById('answer').textContent));
  await page.waitForFunction(() => /lockfast on the defender: 2 of 2 trials, done/.test(document.getElementById('game').textContent),
    null, { timeout: 240000 });
  const g = (await snapshot()).game;
  console.log(`console: a game from the page ${JSON.stringify(g)}`);
  assert.equal(g.active, false);
  assert.equal(g.trials, 2, 'LockFast counts every trial');
  assert.equal(Object.values(g.outcomes).reduce((a, b) => a + b, 0), 2);
  // and the program plays on after it
  const before = await snapshot();
  await new Promise((r) => setTimeout(r, 1000));
  assert.ok((await snapshot()).cycle > before.cycle);
});

test('stop and start from the page hold and resume the virtual table', async () => {
  await page.click('#pause');
  await page.waitForFunction(() => /paused.*true/.test(document.getElementById('answer').textContent));
  const a = await snapshot();
  await new Promise((r) => setTimeout(r, 600));
  const b = await snapshot();
  assert.equal(b.paused, true);
  assert.equal(b.cycle, a.cycle, 'no cycle played while stopped');
  await page.click('#resume');
  await page.waitForFunction(() => /paused.*false/.test(document.getElementById('answer').textContent));
  await new Promise((r) => setTimeout(r, 600));
  assert.ok((await snapshot()).cycle > b.cycle);
});

test('Iterate Offline runs and reports its steps and time', async () => {
  await page.click('#iterate');
  await page.waitForFunction(() => /iterate_offline: .*"steps"/.test(document.getElementById('answer').textContent), null, { timeout: 60000 });
  const text = await page.textContent('#answer');
  const j = JSON.parse(text.slice(text.indexOf('{')));
  console.log(`console: Iterate Offline ${JSON.stringify(j)}`);
  assert.equal(j.converged, true);
  assert.ok(Number.isInteger(j.steps) && j.steps >= 0 && j.seconds >= 0 && Number.isInteger(j.policy_changed));
});

test('Save table writes the table atomically and it loads', async () => {
  await page.fill('#save-file', SAVED);
  await page.click('#save');
  await page.waitForFunction(() => /save_table: .*"file"/.test(document.getElementById('answer').textContent));
  assert.ok(existsSync(path.join(root, SAVED)));
  const described = JSON.parse(execFileSync(kicker, ['table', 'show', SAVED, '--json'], { cwd: root }).toString());
  assert.ok(described, 'kicker table reads the saved file');
});

test('a click on a state shows its actions with Q values and transitions', async () => {
  await page.waitForFunction(() => window.kickerConsole.policies > 0);
  const spot = await page.evaluate(() => window.kickerPolicyView.placeOf('AttackerMiddleKickableStill'));
  await page.click('#policy', { position: { x: spot[0], y: spot[1] } });
  await page.waitForSelector('#state-detail table');
  const text = await page.textContent('#state-detail');
  assert.match(text, /AttackerMiddleKickableStill/);
  assert.match(text, /Kick/);
});

test('the page update rate and a screenshot go to out/', async () => {
  const c0 = (await snapshot()).cycle;
  const m = await page.evaluate(async () => {
    const s = window.kickerConsole;
    const f0 = s.frames, n0 = s.snapshots, d0 = s.drawMs, t0 = performance.now();
    await new Promise((r) => setTimeout(r, 5000));
    const dt = (performance.now() - t0) / 1000;
    return { fps: (s.frames - f0) / dt, received: (s.snapshots - n0) / dt, drawMs: (s.drawMs - d0) / Math.max(1, s.frames - f0), seconds: dt };
  });
  const c1 = (await snapshot()).cycle;
  const loop = (c1 - c0) / m.seconds;  // the virtual table's cycles per second over about the same time
  const figures = {
    page_updates_per_second: m.fps,
    snapshots_received_per_second: m.received,
    loop_cycles_per_second: loop,
    draw_ms_per_frame: m.drawMs,
    draws_per_second_possible: 1000 / m.drawMs,
  };
  writeFileSync(path.join(OUT, 'console_fps.json'), JSON.stringify(figures, null, 2));
  console.log(`console: the page drew ${m.fps.toFixed(1)} new snapshots per second (target ≥ 25), ` +
    `received ${m.received.toFixed(1)}/s, the loop played ${loop.toFixed(1)} cycles/s; ` +
    `a frame takes ${m.drawMs.toFixed(2)} ms to draw (${(1000 / m.drawMs).toFixed(0)} frames/s possible)`);
  await page.screenshot({ path: path.join(OUT, 'console.png'), fullPage: true });
  assert.ok(existsSync(path.join(OUT, 'console.png')));
  assert.ok(m.fps > 0);
  assert.deepEqual(problems, []);
});

test('ending the run from the page stops the program cleanly', async () => {
  await page.click('#end');
  const { code } = await run.exited;
  assert.equal(code, 0, run.out.stderr.slice(-2000));
  assert.match(run.out.stdout, /on the virtual table/);
});
