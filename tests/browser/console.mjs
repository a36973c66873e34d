// The console in a real browser (docs/console.md): Debian's chromium, headless, driven by playwright-core.
// It starts `mend serve` on the ATV example, starts the run as an operator, waits for the generated procedure
// in the inbox, sees the buttons of other roles disabled and an operator's approval refused by the server,
// has a viewer's event stream fail and reconnect with backoff (missing no event), has an expert's bad edit
// refused, approves it as the expert, sees the run finish and stops the console with the operator's Stop
// button. Every step leaves a screenshot in ARTIFACTS.
// Exit 0 passed, 1 failed, 77 skipped (no chromium).
// Usage: node console.mjs MEND SOURCE_DIR ARTIFACTS
import { chromium } from 'playwright-core';
import { spawn, execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, mkdtempSync, writeFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

const [mend, source, artifacts] = process.argv.slice(2);
const browserPath = '/usr/bin/chromium';
if (!existsSync(browserPath)) {
  console.log('browser test: /usr/bin/chromium is not installed (apt-get install chromium): skipped');
  process.exit(77);
}
mkdirSync(artifacts, { recursive: true });
const work = mkdtempSync(join(tmpdir(), 'mend-browser-'));
const repo = join(work, 'mend.db');
const tokens = join(work, 'tokens.txt');
const secrets = { viewer: 'viewer-secret-0123456789', operator: 'operator-secret-0123456789', expert: 'expert-secret-0123456789' };
// Private, as mend serve requires of a token file.
writeFileSync(tokens, `viewer vera ${secrets.viewer}\noperator otto ${secrets.operator}\nexpert erin ${secrets.expert}\n`, { mode: 0o600 });
const cell = join(source, 'examples/cells/atv.yaml');
execFileSync(mend, ['repo', 'import', join(source, 'examples/repository'), '--cell', cell, '--cell',
  join(source, 'examples/procedures/screw_cell.yaml'), '--approve', '--reviewer', 'seed set', '--repo', repo]);

const server = spawn(mend, ['serve', cell, '--scenario', join(source, 'examples/scenarios/atv_run/scenario.yaml'),
  '--repo', repo, '--tokens', tokens, '--port', '0', '--speed', '200', '--seed', '7', '--time-limit', '2',
  '--web', join(source, 'web')]);
const address = await new Promise((resolve, reject) => {
  let err = '';
  server.stderr.on('data', (d) => {
    err += d;
    const m = err.match(/(http:\/\/127\.0\.0\.1:\d+\/)/);
    if (m) resolve(m[1]);
  });
  server.on('exit', (code) => reject(new Error('mend serve ended (' + code + '): ' + err)));
  setTimeout(() => reject(new Error('mend serve did not say where it listens: ' + err)), 20000);
});

let failures = 0;
const check = (ok, what) => {
  console.log((ok ? 'ok   ' : 'FAIL ') + what);
  if (!ok) failures++;
};

const browser = await chromium.launch({ executablePath: browserPath, args: ['--no-sandbox'] });
try {
  const page = await browser.newPage({ viewport: { width: 1366, height: 768 } });
  await page.goto(address);
  await page.fill('#token', secrets.expert);
  await page.click('#connect');
  await page.waitForFunction(() => document.getElementById('status').textContent.startsWith('idle'));
  await page.screenshot({ path: join(artifacts, '1-connected.png') });
  check(await page.locator('#tree summary').first().textContent() === 'atv_line [sequential]', 'the HTN tree is shown');

  // The expert may not start or stop the run: that is an operator's, and the buttons say so.
  check(await page.locator('#start').isDisabled() && await page.locator('#stop').isDisabled(),
    'an expert sees Start and Stop disabled');
  check((await page.locator('#stop').getAttribute('title')).includes('needs the operator role'), 'the disabled Stop says why');
  // The server refuses it anyway.
  const refused = await page.evaluate(async (t) => (await fetch('/api/run/start', { method: 'POST', headers: { Authorization: 'Bearer ' + t } })).status, secrets.expert);
  check(refused === 403, "the server refuses an expert's start (403)");
  await page.fill('#token', secrets.operator);
  await page.click('#connect');
  await page.waitForFunction(() => document.getElementById('status').textContent.startsWith('idle'));
  await page.click('#start');
  await page.waitForSelector('#gantt svg', { timeout: 20000 });
  check(true, 'the plan in force is drawn once the run starts');

  // The generated procedure for the misaligned caliper arrives in the inbox; the operator sees it but an
  // approval needs an expert.
  await page.waitForSelector('.review .approve', { timeout: 30000 });
  await page.screenshot({ path: join(artifacts, '2-inbox.png') });
  check((await page.locator('.review pre.code').textContent()).includes('def recovery_'), 'the inbox shows the code');
  check((await page.locator('.review pre.diff').textContent()).length > 0, 'the inbox shows the structural diff');
  check((await page.locator('.review .effect').textContent()).includes(' s -> '), 'the inbox shows the makespan before and after');
  await page.click('.review .compare');
  const code = await page.locator('#compare-code').boundingBox();
  const diff = await page.locator('#compare-diff').boundingBox();
  check(code && diff && Math.abs(code.y - diff.y) < 2 && diff.x > code.x + code.width - 1 && diff.x + diff.width <= 1366,
    'the proposal opens side by side, on screen: code left, structural diff right');
  await page.screenshot({ path: join(artifacts, '2b-side-by-side.png') });
  await page.click('#compare-close');
  check(await page.locator('.review .approve').isDisabled(), 'an operator sees Approve disabled');
  const approvedByOperator = await page.evaluate(async (t) => (await fetch('/api/reviews/1/approve', { method: 'POST', headers: { Authorization: 'Bearer ' + t } })).status, secrets.operator);
  check(approvedByOperator === 403, "the server refuses an operator's approval (403)");

  // A viewer whose event stream cannot be reached at first: the page says it reconnects, waits longer each
  // time, and once the stream is back shows every event once.
  const viewer = await browser.newPage({ viewport: { width: 1366, height: 768 } });
  let cut = 0;
  await viewer.route('**/api/stream*', (route) => { cut++; return route.abort(); });
  await viewer.goto(address);
  await viewer.fill('#token', secrets.viewer);
  await viewer.click('#connect');
  await viewer.waitForFunction(() => document.getElementById('link').textContent.includes('reconnecting in 2 s'), null, { timeout: 20000 });
  check(cut >= 2, 'the lost stream is tried again with a longer wait (' + cut + ' tries)');
  await viewer.screenshot({ path: join(artifacts, '3-viewer-reconnecting.png') });
  await viewer.unroute('**/api/stream*');
  await viewer.waitForFunction(() => document.getElementById('link').textContent === 'live', null, { timeout: 20000 });
  check(true, 'the stream reconnects once it can');
  await viewer.waitForSelector('.review .approve', { timeout: 20000 });
  check(await viewer.locator('.review .approve').isDisabled() && await viewer.locator('#stop').isDisabled(),
    'a viewer sees Approve and Stop disabled');

  await page.fill('#token', secrets.expert);
  await page.click('#connect');
  await page.waitForSelector('.review .approve', { timeout: 20000 });
  // An edit naming an agent the cell lacks is refused with the place; the review stays open.
  await page.click('.review .edit');
  const draft = await page.locator('.review textarea.edit-code').inputValue();
  await page.fill('.review textarea.edit-code', draft.replace(/agent="[^"]+"/, 'agent="tech_Z9"'));  // the first added task's
  await page.click('.review .approve-edit');
  await page.waitForFunction(() => document.getElementById('error').textContent.includes('does not validate'));
  const findings = await page.locator('.review .findings').textContent();
  check(findings.includes("'tech_Z9'") && /line \d+:\d+/.test(findings), 'a bad edit is refused with the agent and its line: ' + findings);
  await page.screenshot({ path: join(artifacts, '4-edit-refused.png') });
  await page.click('.review .cancel');
  const before = await page.locator('#gantt svg').innerHTML();
  await page.click('.review .approve');
  await page.waitForFunction(() => document.getElementById('status').textContent.includes('every task done'),
    null, { timeout: 60000 });
  await page.waitForTimeout(1500);  // the last redraw
  await page.screenshot({ path: join(artifacts, '5-finished.png'), fullPage: false });
  const after = await page.locator('#gantt svg').innerHTML();
  check(before !== after, 'the schedule changed after the approval');
  const log = await page.locator('#log').textContent();
  check(log.includes('approved by erin'), 'the event log says who approved');
  check((await page.locator('#tree .added').count()) > 0, 'the recovery subtrees are marked in the tree');
  const roles = await page.evaluate(async (t) => {
    const seen = {};
    const walk = (n) => { seen[n.role] = (seen[n.role] || 0) + 1; (n.children || []).forEach(walk); };
    walk((await (await fetch('/api/cell', { headers: { Authorization: 'Bearer ' + t } })).json()).tree);
    return seen;
  }, secrets.viewer);
  check(roles.recovery > 0 && roles.redo > 0 && roles.original > 0,
    'the server gives each node its role: ' + JSON.stringify(roles));
  check((await page.locator('#tree .task[data-role="recovery"]').count()) === roles.recovery -
    (await page.locator('#tree summary.added').count()), 'the page marks the recovery tasks the server names');
  const total = await page.evaluate(async (t) => (await (await fetch('/api/status', { headers: { Authorization: 'Bearer ' + t } })).json()).events, secrets.viewer);
  await viewer.waitForFunction((n) => document.querySelectorAll('#log li').length >= n, total, { timeout: 20000 });
  check(await viewer.locator('#log li').count() === total, 'the reconnected viewer shows each of the ' + total + ' events once');

  // The operator stops the console with the Stop button (after a confirmation): the server ends.
  await page.fill('#token', secrets.operator);
  await page.click('#connect');
  await page.waitForFunction(() => !document.getElementById('stop').disabled);
  const ended = new Promise((resolve) => server.on('exit', (code) => resolve(code)));
  page.once('dialog', (d) => d.accept());
  await page.click('#stop');
  const exit = await Promise.race([ended, new Promise((resolve) => setTimeout(() => resolve('still running'), 20000))]);
  check(exit === 0, 'the Stop button stops the console (mend serve exit ' + exit + ')');
} catch (e) {
  console.log('FAIL ' + e.message);
  failures++;
} finally {
  await browser.close();
  server.kill('SIGINT');
  rmSync(work, { recursive: true, force: true });
}
console.log(`browser test: ${failures === 0 ? 'passed' : failures + ' check(s) failed'}; screenshots in ${artifacts}`);
process.exit(failures === 0 ? 0 : 1);
