#!/usr/bin/env node
// Drives an operator's console (ui/) in headless Debian Chromium and checks
// what an operator would: the page loads without console errors, the map is
// drawn, a click on the map sets the goal (the API then reports it), a goal in
// an obstacle is refused with a message, Start starts, the robot and the
// object move on the page, Stop stops. Works against any console URL: the
// fake session of tests/ui or the real app (`corridor_push sim --ui PORT --hold`).
//
//   node console_check.mjs --url http://127.0.0.1:PORT/ [--token T]
//        [--goal X,Y]            click here on the map (default: the scene's goal)
//        [--refused-goal X,Y]    also click here first and expect a refusal message
//        [--no-goal]             do not click a goal
//        [--no-move]             do not wait for the robot/object to move
//        [--no-object-move]      wait for the robot only
//        [--no-stop]             leave the run going (no Stop click)
//        [--screenshot FILE]     PNG of the console, taken while it runs
//        [--timeout SECONDS]     per waiting step (default 60)
//        [--chromium PATH]       default /usr/bin/chromium
//        [--size WxH]            viewport (default 1600x1000)
//        [--movers N]            expect N movers drawn on the map (default: none checked)
//        [--viewers N]           N browsers in all (separate browser contexts,
//                                so separate connection pools): the other
//                                N-1 must stay live, with video, meanwhile
//
// Prints one line per step ("ok" / "FAIL"), then a JSON line starting with
// "console_check:" holding timestamps (epoch ms) of the clicks (and
// stop_sent_ms: when the page's click handler sent POST /api/stop), and exits
// 0 when every step passed, 1 otherwise, 2 on bad arguments.
import { launchLoopbackBrowser, loopbackContext, requireLoopbackUrl } from './loopback_browser.mjs';

function parseArgs(argv) {
  const a = { token: '', goal: null, refusedGoal: null, clickGoal: true, move: true, objectMove: true,
    stop: true, viewers: 1, movers: 0, screenshot: null, timeout: 60, chromium: '/usr/bin/chromium', width: 1600, height: 1000 };
  const xy = (name, v) => {
    const m = /^(-?[\d.]+),(-?[\d.]+)$/.exec(v || '');
    if (!m) usage(`${name} wants X,Y in metres, got '${v}'`);
    return { x: Number(m[1]), y: Number(m[2]) };
  };
  for (let i = 2; i < argv.length; ++i) {
    const k = argv[i], v = argv[i + 1];
    switch (k) {
      case '--url': a.url = v; ++i; break;
      case '--token': a.token = v; ++i; break;
      case '--goal': a.goal = xy(k, v); ++i; break;
      case '--refused-goal': a.refusedGoal = xy(k, v); ++i; break;
      case '--no-goal': a.clickGoal = false; break;
      case '--no-move': a.move = false; break;
      case '--no-object-move': a.objectMove = false; break;
      case '--no-stop': a.stop = false; break;
      case '--screenshot': a.screenshot = v; ++i; break;
      case '--timeout': a.timeout = Number(v); ++i; if (!(a.timeout > 0)) usage(`--timeout wants seconds, got '${v}'`); break;
      case '--chromium': a.chromium = v; ++i; break;
      case '--movers': a.movers = Number(v); ++i; if (!(a.movers >= 0 && a.movers <= 100)) usage(`--movers wants 0..100, got '${v}'`); break;
      case '--viewers': a.viewers = Number(v); ++i; if (!(a.viewers >= 1 && a.viewers <= 20)) usage(`--viewers wants 1..20, got '${v}'`); break;
      case '--size': {
        const m = /^(\d+)x(\d+)$/.exec(v || '');
        if (!m) usage(`--size wants WxH, got '${v}'`);
        a.width = Number(m[1]); a.height = Number(m[2]); ++i; break;
      }
      default: usage(`unknown argument '${k}'`);
    }
  }
  if (!a.url) usage('--url is required');
  requireLoopbackUrl(a.url, usage);
  if (!a.url.endsWith('/')) a.url += '/';
  return a;
}

function usage(message) {
  console.error(`console_check: ${message}\nusage: node console_check.mjs --url URL [--token T] [--goal X,Y] [--refused-goal X,Y] [--no-goal] [--no-move] [--no-object-move] [--no-stop] [--screenshot FILE] [--timeout S] [--chromium PATH] [--size WxH] [--movers N] [--viewers N]`);
  process.exit(2);
}

const args = parseArgs(process.argv);
const results = [];
const times = {};
function pass(step, detail = '') { results.push(true); console.log(`ok    ${step}${detail ? ': ' + detail : ''}`); }
function fail(step, detail) { results.push(false); console.log(`FAIL  ${step}: ${detail}`); }

// The API, straight from node (not through the page), so that what the page
// shows is checked against what the server holds.
async function api(path, options = {}) {
  const headers = { ...(options.headers || {}) };
  if (args.token) headers.Authorization = `Bearer ${args.token}`;
  const res = await fetch(new URL(path.replace(/^\//, ''), args.url), { ...options, headers });
  return { status: res.status, body: await res.json().catch(() => null) };
}

async function until(what, predicate, timeoutS = args.timeout) {
  const end = Date.now() + timeoutS * 1000;
  let last;
  while (Date.now() < end) {
    try { last = await predicate(); if (last) return last; } catch (e) { last = e; }
    await new Promise(r => setTimeout(r, 100));
  }
  throw new Error(`timed out after ${timeoutS} s waiting for ${what}${last instanceof Error ? ` (${last.message})` : ''}`);
}

const near = (p, q, tol) => p && q && Math.hypot(p.x - q.x, p.y - q.y) <= tol;

let browser, context, page;
const consoleErrors = [];
let expectingRefusal = false;
let exitCode = 1;
try {
  // Playwright gives the browser a fresh, empty profile (--user-data-dir) of its own.
  // The browser reaches only the app under test (loopback_browser.mjs).
  browser = await launchLoopbackBrowser(args.chromium);
  context = await loopbackContext(browser, { viewport: { width: args.width, height: args.height } });
  page = await context.newPage();
  page.on('console', msg => {
    if (msg.type() !== 'error') return;
    const where = (msg.location() && msg.location().url) || '';
    // The refused goal's 400 is what we asked for; Chromium logs it as an error.
    if (expectingRefusal && /status of 400/.test(msg.text()) && where.includes('/api/goal')) return;
    consoleErrors.push(`${msg.text()} ${where}`);
  });
  page.on('pageerror', e => consoleErrors.push(`page error: ${e.message}`));

  // 1. The page loads and talks to the API.
  const pageUrl = new URL(args.url);
  if (args.token) pageUrl.searchParams.set('token', args.token);
  const response = await page.goto(pageUrl.href, { waitUntil: 'load' });
  if (!response || response.status() !== 200) throw new Error(`page answered ${response && response.status()}`);
  await page.waitForFunction(() => window.cpConsole && window.cpConsole.state(), null, { timeout: args.timeout * 1000 });
  pass('page loads and reads /api/state');

  // The other viewers: each its own browser context (own connections), as
  // if on another laptop; their errors count too.
  const others = [];
  for (let i = 1; i < args.viewers; ++i) {
    const ctx = await loopbackContext(browser, { viewport: { width: 1280, height: 800 } });
    const p = await ctx.newPage();
    p.on('console', msg => { if (msg.type() === 'error') consoleErrors.push(`viewer ${i}: ${msg.text()}`); });
    p.on('pageerror', e => consoleErrors.push(`viewer ${i}: page error: ${e.message}`));
    await p.goto(pageUrl.href, { waitUntil: 'load' });
    others.push(p);
  }
  const viewerSnapshot = () => Promise.all(others.map(p => p.evaluate(() => {
    const s = window.cpConsole && window.cpConsole.state();
    const img = document.getElementById('video');
    return { live: document.getElementById('conn').classList.contains('conn-ok'), t: s ? s.t : null,
      history: window.cpConsole ? window.cpConsole.historyLength() : 0, video: img.naturalWidth > 0 };
  })));
  if (others.length) {
    await until(`${others.length} more viewers to be live with video`, async () =>
      (await viewerSnapshot()).every(v => v.live && v.video));
    pass('more viewers', `${others.length} more browsers live, each with the video`);
  }

  // 2. The map is drawn: the canvas has content beside its background.
  const scene = (await api('/api/scene')).body;
  const drawnFraction = await until('the map to be drawn', async () => {
    const f = await page.evaluate(() => {
      const c = document.getElementById('map');
      const g = c.getContext('2d');
      const d = g.getImageData(0, 0, c.width, c.height).data;
      let n = 0;
      const [r0, g0, b0] = [d[0], d[1], d[2]];  // the corner: background
      for (let i = 0; i < d.length; i += 16) if (Math.abs(d[i] - r0) + Math.abs(d[i + 1] - g0) + Math.abs(d[i + 2] - b0) > 12) ++n;
      return n / (d.length / 16);
    });
    return f > 0.05 ? f : false;
  });
  pass('map drawn', `${(100 * drawnFraction).toFixed(0)}% of the canvas, ${scene.path.length} path points${scene.map ? `, map ${scene.map.width}x${scene.map.height}` : ''}`);

  const clickWorld = async (p) => {
    const at = await page.evaluate(([x, y]) => window.cpConsole.worldToClient(x, y), [p.x, p.y]);
    await page.mouse.click(at.x, at.y);
    return at;
  };
  const goalBefore = (await api('/api/state')).body.goal;
  const res = scene.map ? scene.map.resolution : 0.05;

  // 3. A goal in an obstacle is refused, with the app's message on the page.
  if (args.refusedGoal) {
    expectingRefusal = true;
    await clickWorld(args.refusedGoal);
    const shown = await until('the refusal message', () => page.evaluate(() => {
      const el = document.getElementById('goal-message');
      return el.classList.contains('error') && el.textContent;
    }), 10);
    const goalNow = (await api('/api/state')).body.goal;
    if (JSON.stringify(goalNow) !== JSON.stringify(goalBefore)) fail('goal refused', `the API goal changed to ${JSON.stringify(goalNow)}`);
    else pass('goal refused', `page says "${shown}"`);
    expectingRefusal = false;
  }

  // 4. A click on the map sets the goal, and the API reports it.
  if (args.clickGoal) {
    const goal = args.goal || scene.goal;
    if (!goal) throw new Error('no --goal given and the scene has none');
    times.goal_click_ms = Date.now();
    await clickWorld(goal);
    const reported = await until(`the API to report goal (${goal.x}, ${goal.y})`, async () => {
      const g = (await api('/api/state')).body.goal;
      return near(g, goal, Math.max(0.05, 2 * res)) && g;
    }, 15);
    pass('goal set by a click', `API goal (${reported.x.toFixed(3)}, ${reported.y.toFixed(3)})`);
  }

  // 5. Start.
  const drawnAt = () => page.evaluate(() => window.cpConsole.drawn() || {});
  await until('the robot to be drawn', async () => (await drawnAt()).robot, 30);
  if (args.movers > 0) {
    await until(`${args.movers} mover(s) to be drawn`, async () => (await drawnAt()).movers === args.movers, 30);
    pass('movers drawn', `${args.movers} on the map`);
  }
  const before = await drawnAt();
  times.start_click_ms = Date.now();
  await page.click('#start-btn');
  await until('the API to report started', async () => (await api('/api/state')).body.started, 15);
  pass('Start', 'the API reports started');

  // 6. The robot (and the object) move on the page.
  if (args.move) {
    const moved = (a, b) => a && b && Math.hypot(a.x - b.x, a.y - b.y);
    const robotMove = await until('the robot to move on the page', async () => {
      const d = moved((await drawnAt()).robot, before.robot);
      return d > 5 && d;
    });
    pass('robot moves on the page', `${robotMove.toFixed(0)} px`);
    if (args.movers > 0) {
      // While the robot drives, the collision monitor's zones are drawn (stop and slowdown, robot and object).
      const zones = await until('the monitor zones to be drawn', async () => (await drawnAt()).zones >= 4 && (await drawnAt()).zones, 30);
      pass('monitor zones drawn', `${zones} outlines`);
    }
    if (args.objectMove) {
      const objectMove = await until('the object to move on the page', async () => {
        const now = await drawnAt();
        const d = moved(now.object, before.object);
        return d > 5 && d;
      });
      pass('object moves on the page', `${objectMove.toFixed(0)} px`);
    }
  }
  // The other viewers kept up meanwhile: live, and their clock moved on.
  if (others.length) {
    const a = await viewerSnapshot();
    const b = await until('the other viewers to follow the run', async () => {
      const now = await viewerSnapshot();
      return now.every((v, i) => v.live && v.video && v.t > a[i].t) && now;
    });
    pass('all viewers follow the run', b.map(v => `t ${v.t.toFixed(1)} s`).join(', '));
  }
  // Let the plots fill in a little before the picture.
  await page.waitForTimeout(1500);
  if (args.screenshot) {
    await page.screenshot({ path: args.screenshot });
    pass('screenshot', args.screenshot);
  }

  // 7. Stop.
  if (args.stop) {
    times.stop_click_ms = Date.now();
    await page.click('#stop-btn');
    await until('the API to report stopped', async () => (await api('/api/state')).body.stopped, 15);
    times.stop_reported_ms = Date.now();
    times.stop_sent_ms = await page.evaluate(() => window.cpConsole.stopSentAt());
    pass('Stop', `the API reports stopped ${times.stop_reported_ms - times.stop_click_ms} ms after the click`);
  }

  if (consoleErrors.length) fail('no console errors', consoleErrors.join(' | '));
  else pass('no console errors');
  exitCode = results.every(Boolean) ? 0 : 1;
} catch (e) {
  fail('console check', e.message);
  if (consoleErrors.length) console.log(`console errors: ${consoleErrors.join(' | ')}`);
  if (page && args.screenshot) {
    // The picture of the failure is worth more than the one of success.
    await page.screenshot({ path: args.screenshot }).catch(() => {});
    console.log(`screenshot of the failure: ${args.screenshot}`);
  }
  exitCode = 1;
} finally {
  if (browser) await browser.close().catch(() => {});
}
console.log(`console_check: ${JSON.stringify({ passed: exitCode === 0, steps_ok: results.filter(Boolean).length, steps_failed: results.filter(r => !r).length, ...times })}`);
process.exit(exitCode);
