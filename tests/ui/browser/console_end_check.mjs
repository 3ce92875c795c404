#!/usr/bin/env node
// The console after the push ended, in headless Debian Chromium: the page
// shows the end message with what the server's summary (summary.json) says
// (delivered or not, pushed, final error, push time), the log panel holds
// the app's warnings, the robot panel its link; then a screenshot.
//
//   node console_end_check.mjs --url http://127.0.0.1:PORT/ --screenshot FILE
//        [--token T] [--expect-log TEXT] [--timeout SECONDS] [--chromium PATH] [--size WxH]
//
// Prints one line per step ("ok" / "FAIL"), then "console_end_check: {json}"
// with the end message and the log lines as the page shows them; exits 0
// when every step passed, 1 otherwise, 2 on bad arguments.
import { launchLoopbackBrowser, loopbackContext, requireLoopbackUrl } from './loopback_browser.mjs';

function usage(message) {
  console.error(`console_end_check: ${message}\nusage: node console_end_check.mjs --url URL --screenshot FILE [--token T] [--expect-log TEXT] [--timeout S] [--chromium PATH] [--size WxH]`);
  process.exit(2);
}

const a = { token: '', expectLog: null, timeout: 60, chromium: '/usr/bin/chromium', width: 1600, height: 1100 };
for (let i = 2; i < process.argv.length; ++i) {
  const k = process.argv[i], v = process.argv[i + 1];
  switch (k) {
    case '--url': a.url = v; ++i; break;
    case '--token': a.token = v; ++i; break;
    case '--screenshot': a.screenshot = v; ++i; break;
    case '--expect-log': a.expectLog = v; ++i; break;
    case '--timeout': a.timeout = Number(v); ++i; if (!(a.timeout > 0)) usage(`--timeout wants seconds, got '${v}'`); break;
    case '--chromium': a.chromium = v; ++i; break;
    case '--size': {
      const m = /^(\d+)x(\d+)$/.exec(v || '');
      if (!m) usage(`--size wants WxH, got '${v}'`);
      a.width = Number(m[1]); a.height = Number(m[2]); ++i; break;
    }
    default: usage(`unknown argument '${k}'`);
  }
}
if (!a.url) usage('--url is required');
if (!a.screenshot) usage('--screenshot is required');
requireLoopbackUrl(a.url, usage);
if (!a.url.endsWith('/')) a.url += '/';

const results = [];
function pass(step, detail = '') { results.push(true); console.log(`ok    ${step}${detail ? ': ' + detail : ''}`); }
function fail(step, detail) { results.push(false); console.log(`FAIL  ${step}: ${detail}`); }

let browser;
let exitCode = 1;
const report = {};
try {
  // The browser reaches only the app under test (loopback_browser.mjs).
  browser = await launchLoopbackBrowser(a.chromium);
  const context = await loopbackContext(browser, { viewport: { width: a.width, height: a.height } });
  const page = await context.newPage();
  const errors = [];
  page.on('console', msg => { if (msg.type() === 'error') errors.push(msg.text()); });
  page.on('pageerror', e => errors.push(`page error: ${e.message}`));
  const url = new URL(a.url);
  if (a.token) url.searchParams.set('token', a.token);
  await page.goto(url.href, { waitUntil: 'load' });

  // The end: the server says ended, and the page shows its message.
  await page.waitForFunction(() => {
    const s = window.cpConsole && window.cpConsole.state();
    const el = document.getElementById('end-message');
    return s && s.ended && s.summary && el && !el.hidden && el.textContent.length > 0;
  }, null, { timeout: a.timeout * 1000 });
  const seen = await page.evaluate(() => ({
    summary: window.cpConsole.state().summary,
    message: document.getElementById('end-message').textContent,
    log: [...document.querySelectorAll('#log .line')].map(e => e.textContent),
    link: document.getElementById('ro-link').textContent,
    clockLabel: document.getElementById('clock-label').textContent,
    history: window.cpConsole.historyLength(),
  }));
  Object.assign(report, { message: seen.message, log: seen.log, link: seen.link });
  pass('end message shown', seen.message);

  const s = seen.summary;
  const want = [s.delivered ? 'Run ended: Delivered' : 'Run ended: Not delivered', `end state ${s.end_state}`];
  if (s.pushed) {
    want.push(`final error ${s.final_error_m.toFixed(3)} m`, `push time ${s.time_s.toFixed(1)} s`);
  } else {
    want.push('no push');
  }
  const missing = want.filter(w => !seen.message.includes(w));
  if (missing.length) fail('end message states the summary', `missing ${JSON.stringify(missing)} in '${seen.message}'`);
  else pass('end message states the summary', want.join(' | '));

  if (a.expectLog) {
    if (seen.log.some(l => l.includes(a.expectLog))) pass('log panel', `holds '${a.expectLog}' (${seen.log.length} lines)`);
    else fail('log panel', `no line with '${a.expectLog}' in ${JSON.stringify(seen.log)}`);
  }
  if (/^(connected|degraded|failed|connecting|disconnected) \(/.test(seen.link) || seen.link.startsWith('no robot')) pass('robot link shown', seen.link);
  else fail('robot link shown', `'${seen.link}'`);

  // Let the plots take the last history poll, then the picture.
  await page.waitForFunction(n => window.cpConsole.historyLength() >= n, seen.history, { timeout: 5000 });
  await page.waitForTimeout(600);
  await page.screenshot({ path: a.screenshot, fullPage: true });
  pass('screenshot', a.screenshot);
  if (errors.length) fail('no page errors', errors.join(' | '));
  else pass('no page errors');
  exitCode = results.every(Boolean) ? 0 : 1;
} catch (e) {
  fail('console end check', e.message);
  exitCode = 1;
} finally {
  if (browser) await browser.close();
  console.log(`console_end_check: ${JSON.stringify({ passed: exitCode === 0, ...report })}`);
  process.exit(exitCode);
}
