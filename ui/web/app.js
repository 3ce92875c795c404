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
const COLUMNS = ['t', 'robot_x', 'robot_y', 'robot_yaw', 'object_x', 'object_y', 'target_x', 'target_y',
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

function showState(s) {
  const badge = $('state-badge');
  const name = s.state || 'waiting';
  badge.textContent = s.stopped && !['stopped', 'done', 'failed'].includes(name) ? `${name} · stop sent` : name;
  badge.className = `badge state-${name.replace(/[^a-z_]/g, '')}`;
  $('state-reason').textContent = s.reason || '';
  $('clock').textContent = fmt(s.t, 1);
  const r = s.robot, o = s.object;
  $('ro-robot').textContent = r ? `x ${fmt(r.x)}  y ${fmt(r.y)}  yaw ${fmt(r.yaw)}${r.ok ? '' : '  (lost)'}` : '–';
  $('ro-object').textContent = o ? `x ${fmt(o.x)}  y ${fmt(o.y)}  r ${fmt(o.radius, 3)}${o.ok ? '' : '  (lost)'}` : '–';
  $('ro-target').textContent = s.target ? `x ${fmt(s.target.x)}  y ${fmt(s.target.y)}` : '–';
  $('ro-goal').textContent = s.goal ? `x ${fmt(s.goal.x)}  y ${fmt(s.goal.y)}` : '–';
  const c = s.command;
  $('ro-command').textContent = c ? `vx ${fmt(c.vx, 3)}  vy ${fmt(c.vy, 3)}  wz ${fmt(c.wz, 3)}` : '–';
  $('ro-speed').textContent = `${fmt(s.speed, 3)} m/s`;
  $('ro-gamma').textContent = `${fmt(s.gamma, 3)} / ${fmt(s.mu_gamma, 3)}`;
  $('ro-alpha').textContent = `${fmt(s.alpha, 3)} / ${fmt(s.mu_alpha, 3)} / ${fmt(s.sigma_alpha, 3)}`;
  $('ro-psi').textContent = fmt(s.psi_push, 3);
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
  sceneVersion = scene.version;
}

let videoSeq = 0;
function updateVideo(frameSeq) {
  const img = $('video');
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
    updateVideo(s.frame_seq);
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
