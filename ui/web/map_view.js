// The map view: a 2-D canvas in world coordinates (metres, y up) with the
// occupancy map, the corridor, the path, trails, the robot and object discs,
// the target point and the goal. Click sets the goal; drag pans; wheel zooms.

// The scene's colours (robot, object, goal, path, corridor, target) are
// replaced by the server's palette (/api/scene "palette", core/palette.hpp),
// the one the figures and the video overlay use; these stand until it came.
const COLORS = {
  background: '#14181d',
  free: [38, 44, 51],
  occupied: [139, 148, 158],
  unknown: [26, 30, 35],
  grid: 'rgba(255,255,255,0.05)',
  path: '#58a6ff',
  corridorFill: 'rgba(56,139,253,0.13)',
  corridorEdge: 'rgba(88,166,255,0.55)',
  robot: '#f0883e',
  object: '#bc8cff',
  target: '#ff7b72',
  goal: '#3fb950',
  command: '#ffa657',
};

// Map pixels recoloured for the dark theme (ROS maps: dark = occupied).
function recolourMap(img) {
  const c = document.createElement('canvas');
  c.width = img.naturalWidth;
  c.height = img.naturalHeight;
  const g = c.getContext('2d');
  g.drawImage(img, 0, 0);
  const data = g.getImageData(0, 0, c.width, c.height);
  const px = data.data;
  for (let i = 0; i < px.length; i += 4) {
    const v = (px[i] + px[i + 1] + px[i + 2]) / 3;
    const rgb = v > 200 ? COLORS.free : v < 100 ? COLORS.occupied : COLORS.unknown;
    px[i] = rgb[0]; px[i + 1] = rgb[1]; px[i + 2] = rgb[2]; px[i + 3] = 255;
  }
  g.putImageData(data, 0, 0);
  return c;
}

export class MapView {
  constructor(canvas, { onClick, onCursor }) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d');
    this.onClick = onClick;
    this.onCursor = onCursor;
    this.scene = null;
    this.mapCanvas = null;
    this.state = null;
    this.trails = { robot: [], object: [], target: [] };
    this.view = null;          // {cx, cy, scale}: world centre and pixels per metre
    this.userMoved = false;    // once panned or zoomed, a new scene keeps the view
    this.drawn = null;         // what the last frame drew (for tests and tooltips)
    this.dirty = true;
    this.installInput();
    new ResizeObserver(() => this.resize()).observe(canvas.parentElement);
    this.resize();
    const loop = () => { if (this.dirty) this.draw(); requestAnimationFrame(loop); };
    requestAnimationFrame(loop);
  }

  setScene(scene, mapImage) {
    this.scene = scene;
    const p = scene.palette;
    if (p) {
      Object.assign(COLORS, { robot: p.robot, object: p.object, goal: p.goal, path: p.path, target: p.target,
        command: p.robot, corridorEdge: p.corridor, corridorFill: p.corridor + '26' });
    }
    this.mapCanvas = mapImage ? recolourMap(mapImage) : null;
    if (!this.userMoved) this.view = null;
    this.dirty = true;
  }

  setState(state) { this.state = state; this.dirty = true; }
  setTrails(trails) { this.trails = trails; this.dirty = true; }

  resize() {
    const r = this.canvas.parentElement.getBoundingClientRect();
    const dpr = window.devicePixelRatio || 1;
    this.cssW = Math.max(50, r.width);
    this.cssH = Math.max(50, r.height);
    this.canvas.width = Math.round(this.cssW * dpr);
    this.canvas.height = Math.round(this.cssH * dpr);
    this.canvas.style.width = this.cssW + 'px';
    this.canvas.style.height = this.cssH + 'px';
    this.dpr = dpr;
    if (!this.userMoved) this.view = null;
    this.dirty = true;
  }

  // The world box to fit: the map, else the path with the robot and goal.
  worldBounds() {
    const s = this.scene;
    if (s && s.map) {
      const [ox, oy] = s.map.origin;
      return { x0: ox, y0: oy, x1: ox + s.map.width * s.map.resolution, y1: oy + s.map.height * s.map.resolution };
    }
    const pts = [];
    if (s) for (const p of s.path) pts.push(p);
    if (s && s.goal) pts.push([s.goal.x, s.goal.y]);
    if (this.state && this.state.robot) pts.push([this.state.robot.x, this.state.robot.y]);
    const good = pts.filter(p => Number.isFinite(p[0]) && Number.isFinite(p[1]));
    if (!good.length) return { x0: -1, y0: -1, x1: 1, y1: 1 };
    const xs = good.map(p => p[0]), ys = good.map(p => p[1]);
    return { x0: Math.min(...xs) - 1, y0: Math.min(...ys) - 1, x1: Math.max(...xs) + 1, y1: Math.max(...ys) + 1 };
  }

  fit() {
    const b = this.worldBounds();
    const margin = 16;
    const scale = Math.min((this.cssW - 2 * margin) / (b.x1 - b.x0), (this.cssH - 2 * margin) / (b.y1 - b.y0));
    this.view = { cx: (b.x0 + b.x1) / 2, cy: (b.y0 + b.y1) / 2, scale: Math.max(scale, 1e-3) };
  }

  // World (m) <-> canvas CSS pixels.
  toPx(x, y) {
    const v = this.view;
    return [this.cssW / 2 + (x - v.cx) * v.scale, this.cssH / 2 - (y - v.cy) * v.scale];
  }
  toWorld(px, py) {
    const v = this.view;
    return [v.cx + (px - this.cssW / 2) / v.scale, v.cy - (py - this.cssH / 2) / v.scale];
  }
  /// Viewport coordinates of a world point (what a mouse click there needs).
  worldToClient(x, y) {
    if (!this.view) this.fit();
    const r = this.canvas.getBoundingClientRect();
    const [px, py] = this.toPx(x, y);
    return { x: r.left + px, y: r.top + py };
  }

  installInput() {
    const c = this.canvas;
    let drag = null;
    const local = e => { const r = c.getBoundingClientRect(); return [e.clientX - r.left, e.clientY - r.top]; };
    c.addEventListener('mousedown', e => { drag = { start: local(e), last: local(e), moved: false }; });
    c.addEventListener('mousemove', e => {
      const p = local(e);
      if (this.view && this.onCursor) this.onCursor(this.toWorld(p[0], p[1]));
      if (!drag) return;
      const dx = p[0] - drag.last[0], dy = p[1] - drag.last[1];
      if (Math.hypot(p[0] - drag.start[0], p[1] - drag.start[1]) > 4) drag.moved = true;
      if (drag.moved && this.view) {
        this.view.cx -= dx / this.view.scale;
        this.view.cy += dy / this.view.scale;
        this.userMoved = true;
        this.dirty = true;
      }
      drag.last = p;
    });
    window.addEventListener('mouseup', e => {
      if (drag && !drag.moved && e.target === c && this.view && this.onClick) {
        const p = local(e);
        this.onClick(this.toWorld(p[0], p[1]));
      }
      drag = null;
    });
    c.addEventListener('mouseleave', () => this.onCursor && this.onCursor(null));
    c.addEventListener('wheel', e => {
      e.preventDefault();
      if (!this.view) return;
      const p = local(e);
      const [wx, wy] = this.toWorld(p[0], p[1]);
      const k = Math.exp(-e.deltaY * 0.0015);
      this.view.scale *= k;
      // Keep the point under the cursor where it is.
      this.view.cx = wx - (p[0] - this.cssW / 2) / this.view.scale;
      this.view.cy = wy + (p[1] - this.cssH / 2) / this.view.scale;
      this.userMoved = true;
      this.dirty = true;
    }, { passive: false });
    c.addEventListener('dblclick', () => { this.userMoved = false; this.view = null; this.dirty = true; });
  }

  draw() {
    this.dirty = false;
    if (!this.view) this.fit();
    const g = this.ctx;
    g.setTransform(this.dpr, 0, 0, this.dpr, 0, 0);
    g.fillStyle = COLORS.background;
    g.fillRect(0, 0, this.cssW, this.cssH);
    const s = this.scene;
    if (s && s.map && this.mapCanvas) {
      const [ox, oy] = s.map.origin;
      const [x0, y0] = this.toPx(ox, oy + s.map.height * s.map.resolution);
      const w = s.map.width * s.map.resolution * this.view.scale;
      const h = s.map.height * s.map.resolution * this.view.scale;
      g.imageSmoothingEnabled = false;
      g.drawImage(this.mapCanvas, x0, y0, w, h);
    }
    this.drawGrid();
    if (s && s.corridor) this.drawCorridor(s.corridor);
    if (s && s.path.length) this.polyline(s.path, COLORS.path, 2);
    this.drawTrails();
    this.roomDrawn = s && Array.isArray(s.room) ? this.drawRoom(s.room) : 0;
    const goal = (this.state && this.state.goal) || (s && s.goal);
    if (goal) this.drawGoal(goal);
    this.drawLive();
    this.drawAxes();
    this.drawScaleBar();
  }

  // The world frame: x and y arrows (1 m) at the origin, or at the lower left
  // corner when the origin is out of view, and metre labels on the grid
  // lines along the bottom and left edges.
  drawAxes() {
    const g = this.ctx;
    const [wx0, wy1] = this.toWorld(0, 0);
    const [wx1, wy0] = this.toWorld(this.cssW, this.cssH);
    const step = this.view.scale > 25 ? 1 : 5;
    g.fillStyle = '#8b949e';
    g.font = '10px system-ui, sans-serif';
    for (let x = Math.ceil(wx0 / step) * step; x <= wx1; x += step) {
      const [px] = this.toPx(x, 0);
      if (px > 40) g.fillText(`${x} m`, px + 2, this.cssH - 30);
    }
    for (let y = Math.ceil(wy0 / step) * step; y <= wy1; y += step) {
      const [, py] = this.toPx(0, y);
      if (py < this.cssH - 40) g.fillText(`${y} m`, 3, py - 2);
    }
    let [ox, oy] = this.toPx(0, 0);
    const inView = ox > 10 && ox < this.cssW - 40 && oy > 40 && oy < this.cssH - 10;
    if (!inView) { ox = this.cssW - 60; oy = this.cssH - 40; }
    const len = Math.max(24, Math.min(60, this.view.scale));
    this.arrow(ox, oy, ox + len, oy, '#e6edf3');
    this.arrow(ox, oy, ox, oy - len, '#e6edf3');
    g.fillStyle = '#e6edf3';
    g.font = '600 11px system-ui, sans-serif';
    g.fillText('x', ox + len + 4, oy + 4);
    g.fillText('y', ox - 3, oy - len - 5);
    if (inView) g.fillText('0', ox - 10, oy + 12);
  }

  drawGrid() {
    const g = this.ctx;
    const [wx0, wy1] = this.toWorld(0, 0);
    const [wx1, wy0] = this.toWorld(this.cssW, this.cssH);
    const step = this.view.scale > 25 ? 1 : 5;
    g.strokeStyle = COLORS.grid;
    g.lineWidth = 1;
    g.beginPath();
    for (let x = Math.ceil(wx0 / step) * step; x <= wx1; x += step) {
      const [px] = this.toPx(x, 0); g.moveTo(px, 0); g.lineTo(px, this.cssH);
    }
    for (let y = Math.ceil(wy0 / step) * step; y <= wy1; y += step) {
      const [, py] = this.toPx(0, y); g.moveTo(0, py); g.lineTo(this.cssW, py);
    }
    g.stroke();
  }

  drawCorridor(c) {
    const g = this.ctx;
    g.beginPath();
    c.left.forEach((p, i) => { const [x, y] = this.toPx(p[0], p[1]); i ? g.lineTo(x, y) : g.moveTo(x, y); });
    for (let i = c.right.length - 1; i >= 0; --i) { const [x, y] = this.toPx(c.right[i][0], c.right[i][1]); g.lineTo(x, y); }
    g.closePath();
    g.fillStyle = COLORS.corridorFill;
    g.fill();
    g.setLineDash([6, 4]);
    this.polyline(c.left, COLORS.corridorEdge, 1.2);
    this.polyline(c.right, COLORS.corridorEdge, 1.2);
    g.setLineDash([]);
  }

  polyline(pts, color, width) {
    const g = this.ctx;
    g.strokeStyle = color;
    g.lineWidth = width;
    g.lineJoin = 'round';
    g.beginPath();
    let open = false;
    for (const p of pts) {
      if (!Number.isFinite(p[0]) || !Number.isFinite(p[1])) { open = false; continue; }
      const [x, y] = this.toPx(p[0], p[1]);
      if (open) g.lineTo(x, y); else { g.moveTo(x, y); open = true; }
    }
    g.stroke();
  }

  drawTrails() {
    const g = this.ctx;
    g.globalAlpha = 0.75;
    this.polyline(this.trails.object, COLORS.object, 1.5);
    this.polyline(this.trails.robot, COLORS.robot, 1.5);
    g.globalAlpha = 0.45;
    g.fillStyle = COLORS.target;
    for (const p of this.trails.target) {
      if (!Number.isFinite(p[0])) continue;
      const [x, y] = this.toPx(p[0], p[1]);
      g.fillRect(x - 1, y - 1, 2, 2);
    }
    g.globalAlpha = 1;
  }

  // The other objects of a room being tidied: still to come in the
  // object's colour (dashed), delivered ones grey, those given up red; the
  // one pushed now is the live object. Returns how many were drawn.
  drawRoom(room) {
    const g = this.ctx;
    let n = 0;
    for (const o of room) {
      if (o.status === 'pushing' || !Number.isFinite(o.x) || !Number.isFinite(o.y)) continue;
      const [px, py] = this.toPx(o.x, o.y);
      const pr = Math.max(3, o.radius * this.view.scale);
      const colour = o.status === 'delivered' ? '#6e7681' : o.status === 'waiting' ? COLORS.object : '#f85149';
      g.beginPath(); g.arc(px, py, pr, 0, 2 * Math.PI);
      if (o.status === 'delivered') { g.fillStyle = colour + '66'; g.fill(); }
      if (o.status === 'waiting') g.setLineDash([4, 3]);
      g.strokeStyle = colour; g.lineWidth = 1.5; g.stroke(); g.setLineDash([]);
      g.fillStyle = colour; g.font = '10px system-ui, sans-serif';
      g.fillText(o.status === 'delivered' && o.order > 0 ? `${o.name} (${o.order})` : o.name, px + pr + 3, py + 3);
      ++n;
    }
    return n;
  }

  drawGoal(goal) {
    const g = this.ctx;
    const [x, y] = this.toPx(goal.x, goal.y);
    g.strokeStyle = COLORS.goal;
    g.lineWidth = 2;
    g.beginPath(); g.arc(x, y, 9, 0, 2 * Math.PI); g.stroke();
    g.beginPath(); g.moveTo(x - 14, y); g.lineTo(x + 14, y); g.moveTo(x, y - 14); g.lineTo(x, y + 14); g.stroke();
    g.fillStyle = COLORS.goal;
    g.font = '600 11px system-ui, sans-serif';
    g.fillText('goal', x + 12, y - 10);
  }

  disc(x, y, r, color) {
    const g = this.ctx;
    const [px, py] = this.toPx(x, y);
    const pr = Math.max(3, r * this.view.scale);
    g.beginPath(); g.arc(px, py, pr, 0, 2 * Math.PI);
    g.fillStyle = color + '44'; g.fill();
    g.strokeStyle = color; g.lineWidth = 2; g.stroke();
    return [px, py, pr];
  }

  // A disc of radius r (m) swept from (x, y) along the unit (dx, dy) over
  // [from, to] metres: the outline of the area it covers, dashed.
  sweep(x, y, r, dx, dy, from, to, color) {
    const g = this.ctx;
    const [ax, ay] = this.toPx(x + from * dx, y + from * dy);
    const [bx, by] = this.toPx(x + to * dx, y + to * dy);
    const pr = Math.max(3, r * this.view.scale);
    const a = Math.atan2(by - ay, bx - ax);  // pixel space: y points down
    g.beginPath();
    g.arc(ax, ay, pr, a + Math.PI / 2, a + 3 * Math.PI / 2);
    g.arc(bx, by, pr, a - Math.PI / 2, a + Math.PI / 2);
    g.closePath();
    g.setLineDash([5, 4]); g.strokeStyle = color; g.lineWidth = 1.5; g.stroke(); g.setLineDash([]);
  }

  // The collision monitor's zones as it swept them this tick: the stop zone
  // (red) and the slowdown zone beyond it (amber), for the robot and, while
  // it drives towards it, the object. Returns how many outlines were drawn.
  drawZones(st) {
    const z = st && st.zone;
    if (!z || !Number.isFinite(z.dx) || !Number.isFinite(z.stop_m) || !st.robot || !st.robot.ok) return 0;
    const discs = [[st.robot.x, st.robot.y, this.scene ? this.scene.robot_radius : 0.23]];
    if (z.object && st.object && st.object.ok && Number.isFinite(st.object.x))
      discs.push([st.object.x, st.object.y, Number.isFinite(st.object.radius) ? st.object.radius : 0.1]);
    let n = 0;
    for (const [x, y, r] of discs) {
      this.sweep(x, y, r, z.dx, z.dy, 0, z.stop_m, '#f85149');
      this.sweep(x, y, r, z.dx, z.dy, z.stop_m, z.stop_m + z.slowdown_m, '#d29922');
      n += 2;
    }
    return n;
  }

  drawLive() {
    const st = this.state;
    const drawn = {};
    drawn.zones = this.drawZones(st);
    if (st && st.object && st.object.ok && Number.isFinite(st.object.x)) {
      const r = Number.isFinite(st.object.radius) ? st.object.radius
        : (this.scene && Number.isFinite(this.scene.object_radius) ? this.scene.object_radius : 0.1);
      const [px, py] = this.disc(st.object.x, st.object.y, r, COLORS.object);
      drawn.object = { x: px, y: py };
      if (st.target) {
        const g = this.ctx;
        const [tx, ty] = this.toPx(st.target.x, st.target.y);
        g.setLineDash([3, 3]); g.strokeStyle = COLORS.target; g.lineWidth = 1;
        g.beginPath(); g.moveTo(px, py); g.lineTo(tx, ty); g.stroke(); g.setLineDash([]);
      }
    }
    if (st && st.target && Number.isFinite(st.target.x)) {
      const g = this.ctx;
      const [tx, ty] = this.toPx(st.target.x, st.target.y);
      g.fillStyle = COLORS.target;
      g.beginPath(); g.arc(tx, ty, 4.5, 0, 2 * Math.PI); g.fill();
      drawn.target = { x: tx, y: ty };
    }
    // People and other movers: grey discs with their velocity (1 s ahead),
    // outlined in the collision monitor's colour while it slows or stops the push.
    const movers = st && Array.isArray(st.movers) ? st.movers : [];
    const ring = st && st.monitor === 'stop' ? '#f85149' : st && st.monitor === 'slowdown' ? '#d29922' : '#8b949e';
    for (const m of movers) {
      if (!Number.isFinite(m.x) || !Number.isFinite(m.y)) continue;
      const [px, py] = this.disc(m.x, m.y, Number.isFinite(m.radius) ? m.radius : 0.25, ring);
      if (Number.isFinite(m.vx) && Number.isFinite(m.vy)) {
        const [ex, ey] = this.toPx(m.x + m.vx, m.y + m.vy);
        if (Math.hypot(ex - px, ey - py) > 2) this.arrow(px, py, ex, ey, ring);
      }
    }
    drawn.movers = movers.filter((m) => Number.isFinite(m.x) && Number.isFinite(m.y)).length;
    if (st && st.robot && st.robot.ok && Number.isFinite(st.robot.x)) {
      const rr = this.scene ? this.scene.robot_radius : 0.23;
      const [px, py, pr] = this.disc(st.robot.x, st.robot.y, rr, COLORS.robot);
      const g = this.ctx;
      // Heading, and the command as a world-frame velocity arrow (2 s ahead).
      const yaw = st.robot.yaw;
      g.strokeStyle = COLORS.robot; g.lineWidth = 2;
      g.beginPath(); g.moveTo(px, py); g.lineTo(px + pr * Math.cos(yaw), py - pr * Math.sin(yaw)); g.stroke();
      const c = st.command;
      if (c && Number.isFinite(c.vx) && Number.isFinite(c.vy)) {
        const wx = c.vx * Math.cos(yaw) - c.vy * Math.sin(yaw);
        const wy = c.vx * Math.sin(yaw) + c.vy * Math.cos(yaw);
        const [ex, ey] = this.toPx(st.robot.x + 2 * wx, st.robot.y + 2 * wy);
        if (Math.hypot(ex - px, ey - py) > 2) this.arrow(px, py, ex, ey, COLORS.command);
      }
      drawn.robot = { x: px, y: py };
    }
    drawn.room = this.roomDrawn || 0;
    this.drawn = drawn;
    // For tests and for anyone inspecting the page: where the robot was drawn.
    this.canvas.dataset.robot = drawn.robot ? `${drawn.robot.x.toFixed(1)},${drawn.robot.y.toFixed(1)}` : '';
    this.canvas.dataset.object = drawn.object ? `${drawn.object.x.toFixed(1)},${drawn.object.y.toFixed(1)}` : '';
  }

  arrow(x0, y0, x1, y1, color) {
    const g = this.ctx;
    const a = Math.atan2(y1 - y0, x1 - x0);
    g.strokeStyle = color; g.fillStyle = color; g.lineWidth = 2;
    g.beginPath(); g.moveTo(x0, y0); g.lineTo(x1, y1); g.stroke();
    g.beginPath(); g.moveTo(x1, y1);
    g.lineTo(x1 - 8 * Math.cos(a - 0.4), y1 - 8 * Math.sin(a - 0.4));
    g.lineTo(x1 - 8 * Math.cos(a + 0.4), y1 - 8 * Math.sin(a + 0.4));
    g.closePath(); g.fill();
  }

  drawScaleBar() {
    const g = this.ctx;
    const metres = this.view.scale > 60 ? 0.5 : this.view.scale > 25 ? 1 : 5;
    const len = metres * this.view.scale;
    const x = 14, y = this.cssH - 14;
    g.strokeStyle = '#c9d1d9'; g.lineWidth = 2;
    g.beginPath(); g.moveTo(x, y - 5); g.lineTo(x, y); g.lineTo(x + len, y); g.lineTo(x + len, y - 5); g.stroke();
    g.fillStyle = '#c9d1d9'; g.font = '11px system-ui, sans-serif';
    g.fillText(`${metres} m`, x + len / 2 - 10, y - 7);
  }
}
