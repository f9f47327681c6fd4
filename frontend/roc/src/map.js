// The map: {n} north up, east to the right, metres, on a canvas.
//
// Drawn from the hello's static information (quays, piers, boats, buoys,
// hazards with their avoid radius, the voyage plan, the operator's dock),
// the frozen plan (every candidate's world polyline with its id, the station
// point), the chosen path once the decision is in, the track coloured by
// mode and the vessel's outline at its pose. Colours come from the OpenBridge
// palette in force (CSS variables), so the map follows day / dusk / night.
// In bev perception mode the server also sends the supervisor's occupancy
// grid as an image (lookout.bev.render_bev: north up, the vessel at the
// centre, the numbered candidates); it is shown in the map's corner.

const MODE_VAR = {AUTONOMY: '--roc-mode-autonomy', FALLBACK: '--roc-mode-fallback', SHARED: '--roc-mode-shared',
  MANUAL: '--roc-mode-manual'};
// the candidate colours of lookout.overlay.PALETTE (the numbers on the camera match the map)
const CANDIDATE = ['#ff3b30', '#ffcc00', '#34c759', '#00c7ff', '#ff2daa', '#ff9500', '#af52de', '#00ffb4', '#ffffff',
  '#5856d6', '#c8ff00', '#ff7878', '#007aff', '#ffd6a5', '#a06e3c'];

export function candidateColour(id) { return CANDIDATE[(id - 1) % CANDIDATE.length]; }

export class MapView {
  constructor(canvas, bevImg) {
    this.canvas = canvas;
    this.bevImg = bevImg || null;
    this.bevUrl = null;
    this.onDraw = null;       // called after each draw that showed a new state
    this.drawnSt = null;
    this.ctx = canvas.getContext('2d');
    this.static = null;
    this.plan = null;
    this.track = [];
    this.st = null;
    this.replayT = null;
    this.colours = {};
    this.pending = false;
    this.draws = 0;
    this.follow = false;
    const btn = document.getElementById('map-view');
    if (btn) {
      btn.addEventListener('click', () => {
        this.follow = !this.follow;
        btn.textContent = this.follow ? 'Fit all' : 'Follow';
        this.redraw();
      });
    }
    new ResizeObserver(() => this.resize()).observe(canvas.parentElement);
    this.themeChanged();
  }

  themeChanged() {
    const cs = getComputedStyle(document.documentElement);
    const v = (name, dflt) => (cs.getPropertyValue(name).trim() || dflt);
    this.colours = {
      water: v('--roc-map-water', '#cfe3ef'), land: v('--roc-map-land', '#c8c3b8'), edge: v('--border-outline-color', '#777'),
      text: v('--element-active-color', '#222'), dim: v('--element-neutral-color', '#666'),
      plan: v('--element-active-color', '#222'), hazard: v('--alert-alarm-color', '#d00'),
      chosen: v('--roc-chosen', '#8e24aa'), vessel: v('--element-active-color', '#111'),
      dock: v('--instrument-enhanced-secondary-color', '#1976d2'),
    };
    for (const [m, name] of Object.entries(MODE_VAR)) this.colours[m] = v(name, '#888');
    this.redraw();
  }

  resize() {
    const r = this.canvas.parentElement.getBoundingClientRect();
    const dpr = window.devicePixelRatio || 1;
    this.canvas.width = Math.max(50, Math.floor(r.width * dpr));
    this.canvas.height = Math.max(50, Math.floor(r.height * dpr));
    this.canvas.style.width = `${r.width}px`;
    this.canvas.style.height = `${r.height}px`;
    this.redraw();
  }

  setBev(url, header) {
    if (!this.bevImg) { URL.revokeObjectURL(url); return; }
    const old = this.bevUrl;
    this.bevUrl = url;
    this.bevImg.onload = () => { if (old) URL.revokeObjectURL(old); };
    this.bevImg.src = url;
    this.bevImg.dataset.t = String(header.t);
    this.bevImg.title = `BEV occupancy at t = ${Number(header.t).toFixed(1)} s (${header.extent_m ?? '?'} m square, ` +
      'north up, the vessel at the centre; white: free, grey: unknown, black: occupied)';
    this.bevImg.hidden = false;
  }

  setStatic(s) { this.static = s; this.redraw(); }
  setPlan(p) { this.plan = p && p.candidates ? p : null; this.redraw(); }
  setTrack(rows) { this.track = rows.slice(); this.redraw(); }

  state(st, replay) {
    this.st = st;
    if (replay) {
      this.replayT = st.t;
    } else {
      const last = this.track[this.track.length - 1];
      if (!last || st.t < last[0] - 1e-6) {
        if (last && st.t < last[0]) this.track = []; // a new run
        this.track.push([st.t, st.x[0], st.x[1], st.mode]);
      } else if (st.t - last[0] >= 0.2) {
        this.track.push([st.t, st.x[0], st.x[1], st.mode]);
      }
    }
    this.redraw();
  }

  redraw() {
    if (this.pending) return;
    this.pending = true;
    requestAnimationFrame(() => { this.pending = false; this.draw(); });
  }

  bounds() {
    if (this.follow && this.st) {
      const [n, e] = this.st.x;
      return [n - 45, n + 45, e - 45, e + 45]; // 90 m around the vessel
    }
    const pts = [];
    const s = this.static;
    if (s) {
      for (const p of s.voyage_plan || []) pts.push(p);
      for (const h of s.hazards || []) pts.push(h.position);
      if (s.dock) pts.push(s.dock);
    }
    for (const r of this.track) pts.push([r[1], r[2]]);
    if (this.st) pts.push(this.st.x);
    if (this.plan) for (const c of this.plan.candidates) for (const p of c.path) pts.push(p);
    if (!pts.length) return null;
    let n0 = Infinity, n1 = -Infinity, e0 = Infinity, e1 = -Infinity;
    for (const p of pts) {
      n0 = Math.min(n0, p[0]); n1 = Math.max(n1, p[0]); e0 = Math.min(e0, p[1]); e1 = Math.max(e1, p[1]);
    }
    return [n0 - 25, n1 + 25, e0 - 25, e1 + 25];
  }

  draw() {
    const {ctx, canvas} = this;
    const W = canvas.width, H = canvas.height;
    const c = this.colours;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.fillStyle = c.water;
    ctx.fillRect(0, 0, W, H);
    const b = this.bounds();
    if (!b) return;
    const k = Math.min(W / (b[3] - b[2]), H / (b[1] - b[0]));
    const cn = (b[0] + b[1]) / 2, ce = (b[2] + b[3]) / 2;
    const X = (e) => W / 2 + (e - ce) * k;
    const Y = (n) => H / 2 - (n - cn) * k;
    const dpr = window.devicePixelRatio || 1;
    const line = (pts, colour, width, dash) => {
      if (pts.length < 2) return;
      ctx.beginPath();
      ctx.setLineDash(dash || []);
      ctx.strokeStyle = colour;
      ctx.lineWidth = width * dpr;
      pts.forEach((p, i) => (i ? ctx.lineTo(X(p[1]), Y(p[0])) : ctx.moveTo(X(p[1]), Y(p[0]))));
      ctx.stroke();
      ctx.setLineDash([]);
    };
    const label = (text, n, e, colour, size = 11) => {
      ctx.font = `${size * dpr}px "Noto Sans", sans-serif`;
      ctx.fillStyle = colour;
      ctx.fillText(text, X(e) + 4 * dpr, Y(n) - 4 * dpr);
    };
    const s = this.static || {};
    ctx.fillStyle = c.land;
    ctx.strokeStyle = c.edge;
    ctx.lineWidth = dpr;
    for (const q of s.quays || []) {
      ctx.beginPath();
      q.forEach((p, i) => (i ? ctx.lineTo(X(p[1]), Y(p[0])) : ctx.moveTo(X(p[1]), Y(p[0]))));
      ctx.closePath();
      ctx.fill();
      ctx.stroke();
    }
    for (const p of s.piers || []) line([p.start, p.end], c.land, Math.max(2, p.width_m * k / dpr));
    for (const bt of s.boats || []) this.hull(bt.position[0], bt.position[1], bt.heading, bt.length_m, bt.beam_m, c.dim, X, Y, true);
    for (const by of s.buoys || []) {
      ctx.fillStyle = '#f08020';
      ctx.beginPath();
      ctx.arc(X(by.position[1]), Y(by.position[0]), 3 * dpr, 0, 2 * Math.PI);
      ctx.fill();
    }
    for (const h of s.hazards || []) {
      if (s.avoid_radius_m) {
        ctx.beginPath();
        ctx.setLineDash([4 * dpr, 4 * dpr]);
        ctx.strokeStyle = c.hazard;
        ctx.lineWidth = dpr;
        ctx.arc(X(h.position[1]), Y(h.position[0]), s.avoid_radius_m * k, 0, 2 * Math.PI);
        ctx.stroke();
        ctx.setLineDash([]);
      }
      ctx.fillStyle = c.hazard;
      ctx.beginPath();
      ctx.arc(X(h.position[1]), Y(h.position[0]), 6 * dpr, 0, 2 * Math.PI);
      ctx.fill();
      label(String(h.kind).toUpperCase(), h.position[0], h.position[1], c.hazard, 12);
    }
    line(s.voyage_plan || [], c.plan, 1.5, [8 * dpr, 5 * dpr]);
    if (s.dock) {
      ctx.strokeStyle = c.dock;
      ctx.lineWidth = 2 * dpr;
      ctx.strokeRect(X(s.dock[1]) - 6 * dpr, Y(s.dock[0]) - 6 * dpr, 12 * dpr, 12 * dpr);
    }
    const st = this.st;
    const decided = st && st.decided && st.choice_id !== null && st.choice_id !== undefined;
    if (this.plan) {
      for (const cand of this.plan.candidates) {
        const chosen = decided && cand.id === st.choice_id;
        if (chosen) continue;
        line(cand.path, decided ? c.dim : candidateColour(cand.id), decided ? 0.8 : 1.4);
        const end = cand.path[cand.path.length - 1];
        label(String(cand.id), end[0], end[1], decided ? c.dim : c.text, 10);
      }
      if (decided && st.choice_id > 0) {
        const cand = this.plan.candidates.find((x) => x.id === st.choice_id);
        if (cand) {
          line(cand.path, c.chosen, 4);
          const end = cand.path[cand.path.length - 1];
          label(`${cand.id} chosen`, end[0], end[1], c.chosen, 12);
        }
      }
      if (this.plan.station_point) {
        const sp = this.plan.station_point;
        ctx.fillStyle = decided && st.choice_id === 0 ? c.chosen : c.dim;
        ctx.fillRect(X(sp[1]) - 3 * dpr, Y(sp[0]) - 3 * dpr, 6 * dpr, 6 * dpr);
        if (decided && st.choice_id === 0) label('0 keep station', sp[0], sp[1], c.chosen, 12);
      }
    }
    // track by mode
    const rows = this.replayT === null ? this.track : this.track.filter((r) => r[0] <= this.replayT + 1e-6);
    // one path per run of rows in the same mode (a stroke per segment grew with the run: 1500 after 5 min)
    ctx.lineWidth = 2.5 * dpr;
    ctx.lineJoin = 'round';
    for (let i = 1; i < rows.length;) {
      const mode = rows[i][3];
      ctx.beginPath();
      ctx.strokeStyle = c[mode] || c.dim;
      ctx.moveTo(X(rows[i - 1][2]), Y(rows[i - 1][1]));
      while (i < rows.length && rows[i][3] === mode) {
        ctx.lineTo(X(rows[i][2]), Y(rows[i][1]));
        i++;
      }
      ctx.stroke();
    }
    ctx.lineJoin = 'miter';
    if (st) {
      const v = s.vessel || {length_m: 8.45, beam_m: 2.8};
      this.hull(st.x[0], st.x[1], st.x[2], v.length_m, v.beam_m, c[st.mode] || c.vessel, X, Y, true, c.vessel);
    }
    // scale bar
    const m = Math.pow(10, Math.floor(Math.log10(120 * dpr / k)));
    const bar = [1, 2, 5].map((f) => f * m).filter((d) => d * k <= 160 * dpr).pop() || m;
    ctx.fillStyle = c.text;
    ctx.fillRect(10 * dpr, H - 14 * dpr, bar * k, 3 * dpr);
    ctx.font = `${11 * dpr}px "Noto Sans", sans-serif`;
    ctx.fillText(`${bar} m`, 10 * dpr, H - 20 * dpr);
    ctx.fillText('N \u2191', W - 34 * dpr, 18 * dpr);
    this.draws++;
    if (st && st !== this.drawnSt) {
      this.drawnSt = st;
      if (this.onDraw) this.onDraw();
    }
  }

  hull(n, e, psi, L, B, fill, X, Y, filled, edge) {
    const {ctx} = this;
    const body = [[L / 2, 0], [0.3 * L, B / 2], [-L / 2, B / 2], [-L / 2, -B / 2], [0.3 * L, -B / 2]];
    const cps = Math.cos(psi), sps = Math.sin(psi);
    ctx.beginPath();
    body.forEach(([x, y], i) => {
      const N = n + cps * x - sps * y, E = e + sps * x + cps * y;
      if (i) ctx.lineTo(X(E), Y(N)); else ctx.moveTo(X(E), Y(N));
    });
    ctx.closePath();
    ctx.fillStyle = fill;
    if (filled) ctx.fill();
    if (edge) {
      ctx.strokeStyle = edge;
      ctx.lineWidth = 1.5 * (window.devicePixelRatio || 1);
      ctx.stroke();
    }
  }
}
