// The console's page: polls the JSON API (ui/README.md), draws the map and
// the plots, and sends goal / start / stop. The token, when the console has
// one, comes from the page's ?token= and goes with every request.
import { MapView } from './map_view.js';
import { Plots } from './plots.js';

const TOKEN = new URLSearchParams(location.search).get('token') || '';
// Keep the token out of the address bar (and of screenshots of it); a reload
// still works with the cookie the server set when the page was opened.
if (TOKEN) window.history.replaceState(null, '', location.pathname);
const STATE_PERIOD_MS = 100;
const HISTORY_PERIOD_MS = 250;
const MAX_HISTORY = 20000;  // client-side columns kept for the plots and trails

const $ = id => document.getElementById(id);

async function api(path, options = {}) {
  const headers = { ...(options.headers || {}) };
  if (TOKEN) headers.Authorization = `Bearer ${TOKEN}`;
  if (options.body !== undefined) headers['Content-Type'] = 'application/json';
  const res = await fetch(path, { ...options, headers, cache: 'no-store' });
  let body = null;
  const type = res.headers.get('Content-Type') || '';
  if (type.includes('application/json')) body = await res.json();
  return { ok: res.ok, status: res.status, body };
}

function fmt(v, digits = 2) { return v == null || !Number.isFinite(v) ? '–' : v.toFixed(digits); }

let toastTimer = null;
function toast(message, kind = 'info') {
  const el = $('toast');
  el.textContent = message;
  el.className = `toast show ${kind}`;
  clearTimeout(toastTimer);
  toastTimer = setTimeout(() => { el.className = 'toast'; }, 4000);
}

function goalMessage(message, kind) {
  const el = $('goal-message');
  el.textContent = message;
  el.className = `goal-message ${kind}`;
}

// ---- history (plots and trails) ----
const COLUMNS = ['t', 'push_t', 'robot_x', 'robot_y', 'robot_yaw', 'object_x', 'object_y', 'target_x', 'target_y',
  'speed', 'gamma', 'mu_gamma', 'psi_push', 'alpha', 'mu_alpha', 'sigma_alpha', 'state'];
const ticks = { next: 0, cols: Object.fromEntries(COLUMNS.map(c => [c, []])) };

function appendHistory(h) {
  if (h.first > ticks.next || h.next < ticks.next) {
    // A gap (we fell behind the ring) or a restarted server: start over.
    for (const c of COLUMNS) ticks.cols[c] = [];
  }
  for (const c of COLUMNS) {
    const col = ticks.cols[c];
    for (const v of h.columns[c]) col.push(v == null ? NaN : v);
    if (col.length > MAX_HISTORY) col.splice(0, col.length - MAX_HISTORY);
  }
  ticks.next = h.next;
}

function trails() {
  const c = ticks.cols;
  const zip = (xs, ys) => xs.map((x, i) => [x, ys[i]]);
  return { robot: zip(c.robot_x, c.robot_y), object: zip(c.object_x, c.object_y), target: zip(c.target_x, c.target_y) };
}

// ---- state display ----
const timingWindow = [];
function showTimings(t) {
  if (!t) return;
  timingWindow.push(t);
  if (timingWindow.length > 100) timingWindow.shift();
  const stages = [['detect', 'detect_ms'], ['estimate', 'estimate_ms'], ['skill', 'skill_ms'], ['send', 'send_ms']];
  const rows = stages.map(([name, key]) => {
    const vals = timingWindow.map(w => w[key]).filter(Number.isFinite);
    const mean = vals.length ? vals.reduce((a, b) => a + b, 0) / vals.length : NaN;
    const max = vals.length ? Math.max(...vals) : NaN;
    return { name, now: t[key], mean, max };
  });
  // The whole tick: the sum of the stages (unknown stages count as 0).
  const sum = w => stages.reduce((a, [, k]) => a + (Number.isFinite(w[k]) ? w[k] : 0), 0);
  const totals = timingWindow.map(sum);
  rows.push({ name: 'tick', now: sum(t), mean: totals.reduce((a, b) => a + b, 0) / totals.length,
    max: Math.max(...totals), total: true });
  const scale = Math.max(1, ...rows.map(r => (Number.isFinite(r.max) ? r.max : 0)));
  $('timings').innerHTML = rows.map(r => `
    <div class="timing-row${r.total ? ' total' : ''}"><span class="name">${r.name}</span>
      <span class="bar"><i style="width:${Number.isFinite(r.now) ? Math.min(100, (100 * r.now) / scale) : 0}%"></i></span>
      <span class="num">${fmt(r.now)}</span><span class="num dim">${fmt(r.mean)}</span><span class="num dim">${fmt(r.max)}</span></div>`).join('');
}

// The end message: what summary.json says (the console is given the same).
function endText(sum) {
  const num = (v, d, unit) => (Number.isFinite(v) ? `${v.toFixed(d)} ${unit}` : 'unknown');
  const head = sum.delivered ? 'Delivered' : 'Not delivered';
  const parts = [`end state ${sum.end_state}${sum.reason ? ` (${sum.reason})` : ''}`];
  if (sum.pushed) {
    parts.push(`final error ${num(sum.final_error_m, 3, 'm')}`, `push time ${num(sum.time_s, 1, 's')}`);
  } else {
    parts.push(`no push (ended after ${num(sum.waited_s, 1, 's')} of waiting)`,
      Number.isFinite(sum.final_error_m) ? `the object ${num(sum.final_error_m, 2, 'm')} from the goal` : 'the object never seen');
  }
  if (sum.corridor_violated) parts.push('corridor violated');
  if (sum.stopped_by_operator) parts.push('stopped by the operator');
  if (sum.runtime_fault) parts.push('runtime fault');
  return { head, detail: parts.join(' · '), ok: !!sum.delivered };
}

function showEnd(s) {
  const el = $('end-message');
  if (!s.ended || !s.summary) { el.hidden = true; return; }
  const e = endText(s.summary);
  el.hidden = false;
  el.className = `end-message ${e.ok ? 'ok' : 'bad'}`;
  el.innerHTML = '';
  const head = document.createElement('span');
  head.textContent = `Run ended: ${e.head}`;
  const detail = document.createElement('span');
  detail.className = 'detail';
  detail.textContent = e.detail;
  el.append(head, detail);
}

function showLink(l) {
  const link = $('ro-link');
  if (!l) {
    link.textContent = 'no robot driven (replay)';
    link.className = '';
    $('ro-bumper').textContent = '–';
    $('ro-battery').textContent = '–';
    $('ro-battery').className = '';
    return;
  }
  link.textContent = `${l.state} (${l.driver})${l.error ? `: ${l.error}` : ''}`;
  link.className = `link-${l.state}`;
  $('ro-bumper').textContent = l.bumper == null ? 'not reported' : l.bumper ? 'PRESSED' : 'released';
  const battery = $('ro-battery');
  battery.textContent = Number.isFinite(l.battery_v)
    ? `${l.battery_v.toFixed(1)} V${l.battery_low ? ' LOW: charge it after this push' : ''}`
    : 'not reported by the driver';
  battery.className = l.battery_low ? 'link-failed' : '';
}

let logShown = -1;
function showLog(s) {
  if (!Array.isArray(s.log) || s.log_next === logShown) return;
  logShown = s.log_next;
  const el = $('log');
  el.innerHTML = '';
  if (!s.log.length) {
    const none = document.createElement('div');
    none.className = 'dim';
    none.textContent = 'no warnings';
    el.append(none);
  }
  for (const l of s.log) {
    const row = document.createElement('div');
    row.className = `line ${l.level}`;
    const t = document.createElement('span');
    t.className = 't';
    t.textContent = Number.isFinite(l.t) ? `${l.t.toFixed(1)} s` : 'start';
    const text = document.createElement('span');
    text.textContent = `${l.level}: ${l.text}`;
    row.append(t, text);
    el.append(row);
  }
  $('log-count').textContent = `${s.log_next} warning or error line${s.log_next === 1 ? '' : 's'} of the app`;
  el.scrollTop = el.scrollHeight;
}

function showState(s) {
  const badge = $('state-badge');
  const name = s.state || 'waiting';
  badge.textContent = s.stopped && !['stopped', 'done', 'failed'].includes(name) ? `${name} · stop sent` : name;
  badge.className = `badge state-${name.replace(/[^a-z_]/g, '')}`;
  const held = s.monitor === 'stop' || s.monitor === 'slowdown'
    ? `collision monitor: ${s.monitor}${Number.isFinite(s.monitor_scale) ? ` (speed x ${s.monitor_scale.toFixed(2)})` : ''}`
    : '';
  $('state-reason').textContent = [s.reason || '', held].filter((x) => x).join(' · ');
  // The push's clock once it runs (summary.json's time_s), the session's before.
  const pushing = Number.isFinite(s.push_t);
  $('clock-label').textContent = pushing ? 'push t' : 'waiting t';
  $('clock').textContent = fmt(pushing ? s.push_t : s.t, 1);
  const r = s.robot, o = s.object;
  $('ro-robot').textContent = r ? `x ${fmt(r.x)} m  y ${fmt(r.y)} m  yaw ${fmt(r.yaw)} rad${r.ok ? '' : '  (lost)'}` : '–';
  $('ro-object').textContent = o ? `x ${fmt(o.x)} m  y ${fmt(o.y)} m  r ${fmt(o.radius, 3)} m${o.ok ? '' : '  (lost)'}` : '–';
  $('ro-target').textContent = s.target ? `x ${fmt(s.target.x)} m  y ${fmt(s.target.y)} m` : '–';
  $('ro-goal').textContent = s.goal ? `x ${fmt(s.goal.x)} m  y ${fmt(s.goal.y)} m` : '–';
  const c = s.command;
  $('ro-command').textContent = c ? `vx ${fmt(c.vx, 3)} m/s  vy ${fmt(c.vy, 3)} m/s  wz ${fmt(c.wz, 3)} rad/s` : '–';
  $('ro-speed').textContent = `${fmt(s.speed, 3)} m/s`;
  $('ro-gamma').textContent = `${fmt(s.gamma, 3)} / ${fmt(s.mu_gamma, 3)} rad`;
  $('ro-alpha').textContent = `${fmt(s.alpha, 3)} / ${fmt(s.mu_alpha, 3)} / ${fmt(s.sigma_alpha, 3)} rad`;
  $('ro-psi').textContent = `${fmt(s.psi_push, 3)} (0..1)`;
  if ('link' in s) showLink(s.link);
  showLog(s);
  showEnd(s);
  showTimings(s.timings);
  $('start-btn').disabled = !!(s.started || s.ended || s.stopped);
  $('start-btn').textContent = s.started ? 'Started' : 'Start';
  $('stop-btn').classList.toggle('sent', !!s.stopped);
  if (s.ended && s.summary && !document.body.dataset.ended) {
    document.body.dataset.ended = '1';
    const delivered = s.summary.delivered;
    toast(`run ended: ${delivered ? 'delivered' : 'not delivered'}${s.summary.stopped_by_operator ? ' (stopped by operator)' : ''}`,
      delivered ? 'ok' : 'warn');
  }
}

function setConnection(ok, text) {
  const el = $('conn');
  el.textContent = text;
  el.className = `conn ${ok ? 'conn-ok' : 'conn-lost'}`;
}

// ---- wiring ----
const mapView = new MapView($('map'), {
  onClick: ([x, y]) => sendGoal(x, y),
  onCursor: p => { $('cursor-pos').textContent = p ? `x ${p[0].toFixed(2)}  y ${p[1].toFixed(2)}` : ''; },
});
const plots = new Plots();

async function sendGoal(x, y) {
  goalMessage(`sending goal (${x.toFixed(2)}, ${y.toFixed(2)})…`, 'pending');
  try {
    const r = await api('/api/goal', { method: 'POST', body: JSON.stringify({ x, y }) });
    if (r.ok) {
      goalMessage(`goal set to (${x.toFixed(2)}, ${y.toFixed(2)})`, 'ok');
    } else {
      const msg = (r.body && r.body.error) || `refused (HTTP ${r.status})`;
      goalMessage(`goal refused: ${msg}`, 'error');
      toast(`goal refused: ${msg}`, 'error');
    }
  } catch (e) {
    goalMessage(`goal not sent: ${e.message}`, 'error');
  }
}

async function post(path, what) {
  try {
    const r = await api(path, { method: 'POST', body: '{}' });
    if (!r.ok) toast(`${what}: ${(r.body && r.body.error) || `HTTP ${r.status}`}`, 'error');
    else toast(what === 'stop' ? 'stop sent: the robot is zeroed' : 'started', what === 'stop' ? 'warn' : 'ok');
  } catch (e) {
    toast(`${what} not sent: ${e.message}`, 'error');
  }
}

$('start-btn').addEventListener('click', () => post('/api/start', 'start'));
// When the last Stop left the page (epoch ms): latency checks compare it
// with the moment the robot got zeros.
let stopSentAt = null;
function sendStop() {
  stopSentAt = Date.now();
  post('/api/stop', 'stop');
}
$('stop-btn').addEventListener('click', sendStop);
window.addEventListener('keydown', e => { if (e.key === 'Escape') sendStop(); });

let sceneVersion = -1;
async function loadScene() {
  const r = await api('/api/scene');
  if (!r.ok) return;
  const scene = r.body;
  let image = null;
  if (scene.map) {
    image = new Image();
    image.src = scene.map.url + (TOKEN ? `?token=${encodeURIComponent(TOKEN)}` : '');
    await image.decode();
  }
  mapView.setScene(scene, image);
  showRoom(scene.room || []);
  // The scene's colours for the legend, from the same palette as the map.
  if (scene.palette) {
    for (const [thing, colour] of Object.entries(scene.palette)) document.documentElement.style.setProperty(`--c-${thing}`, colour);
  }
  sceneVersion = scene.version;
}

// A tidy run's queue: the object pushed now, those to come, then the
// delivered ones (greyed, with their order) and those given up (why).
function showRoom(room) {
  $('room-panel').hidden = room.length === 0;
  const delivered = room.filter(o => o.status === 'delivered').length;
  $('room-count').textContent = room.length ? `${delivered} of ${room.length} delivered` : '';
  const list = $('room-queue');
  list.replaceChildren(...room.map(o => {
    const li = document.createElement('li');
    li.className = `room-${o.status.replace(' ', '-')}`;
    li.dataset.status = o.status;
    const what = o.status === 'delivered' && o.order > 0 ? `delivered (${o.order})` : o.status;
    li.textContent = `${o.name} · ${what}` + (o.reason ? ` · ${o.reason}` : '');
    return li;
  }));
}

let videoSeq = 0;
let stillShown = false;
function updateVideo(frameSeq, ended) {
  const img = $('video');
  // After the end the stream stops: the last frame as a still, for review.
  if (ended && frameSeq > 0 && !stillShown) {
    stillShown = true;
    img.src = `/api/frame.jpg?seq=${frameSeq}` + (TOKEN ? `&token=${encodeURIComponent(TOKEN)}` : '');
    $('video-status').textContent = `last frame ${frameSeq}`;
    return;
  }
  if (stillShown) return;
  if (frameSeq > 0 && !img.getAttribute('src')) {
    img.src = '/video.mjpg' + (TOKEN ? `?token=${encodeURIComponent(TOKEN)}` : '');
  }
  if (frameSeq !== videoSeq) { $('video-status').textContent = `frame ${frameSeq}`; videoSeq = frameSeq; }
}

let lastState = null;
let historyBusy = false;
async function pollState() {
  try {
    const r = await api('/api/state');
    if (r.status === 401) { setConnection(false, 'token refused'); return; }
    if (!r.ok) throw new Error(`HTTP ${r.status}`);
    const s = r.body;
    lastState = s;
    setConnection(true, 'live');
    if (s.scene_version !== sceneVersion) await loadScene();
    showState(s);
    mapView.setState(s);
    updateVideo(s.frame_seq, s.ended);
  } catch (e) {
    setConnection(false, 'connection lost');
  } finally {
    setTimeout(pollState, STATE_PERIOD_MS);
  }
}

async function pollHistory() {
  try {
    if (!historyBusy && lastState && lastState.history_next !== ticks.next) {
      historyBusy = true;
      const r = await api(`/api/history?since=${ticks.next}`);
      if (r.ok) {
        appendHistory(r.body);
        mapView.setTrails(trails());
        plots.update(ticks.cols);
      }
    }
  } catch (e) {
    // pollState reports the connection
  } finally {
    historyBusy = false;
    setTimeout(pollHistory, HISTORY_PERIOD_MS);
  }
}

// What the page drew, for browser tests and for inspecting from the devtools.
window.cpConsole = {
  worldToClient: (x, y) => mapView.worldToClient(x, y),
  drawn: () => mapView.drawn,
  state: () => lastState,
  historyLength: () => ticks.cols.t.length,
  stopSentAt: () => stopSentAt,
};

pollState();
pollHistory();
