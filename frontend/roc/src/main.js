// The live ROC page: connection, messages, and the wiring of the panels.
//
// One websocket to /ws (the page's own host; ?token= carried over from the
// page's address). It reconnects by itself with a growing delay (0.5 s .. 5 s)
// and, once connected again, gets the whole picture in its hello message.
// Binary frames are camera images (see protocol.py: 4-byte header length,
// JSON header, image bytes). window.__roc exposes the state and the page's
// own measurements for the tests and the benchmark.

import '@oicl/openbridge-webcomponents/dist/components/top-bar/top-bar.js';
import '@oicl/openbridge-webcomponents/dist/components/button/button.js';
import '@oicl/openbridge-webcomponents/dist/components/alert-button/alert-button.js';
import '@oicl/openbridge-webcomponents/dist/components/alert-menu-item/alert-menu-item.js';
import '@oicl/openbridge-webcomponents/dist/components/alert-icon/alert-icon.js';
import '@oicl/openbridge-webcomponents/dist/components/toggle-button-group/toggle-button-group.js';
import '@oicl/openbridge-webcomponents/dist/components/toggle-button-option/toggle-button-option.js';
import '@oicl/openbridge-webcomponents/dist/navigation-instruments/instrument-field/instrument-field.js';

import {MapView} from './map.js';
import {Stick} from './input.js';
import {Panels} from './panels.js';
import {ReplayBar} from './replay.js';

const params = new URLSearchParams(location.search);
const token = params.get('token');
const clientId = sessionStorage.getItem('roc-client') ||
  (() => {
    const id = 'page-' + Math.random().toString(36).slice(2, 10);
    sessionStorage.setItem('roc-client', id);
    return id;
  })();

const metrics = {
  stateLatencyMs: [], // state produced in the loop -> banner painted
  eventLatencyMs: [], // event in the loop -> its DOM update painted
  stateRecvMs: [], // state produced in the loop -> its message handled by the page (server + socket)
  eventRecvMs: [], // event in the loop -> its message handled by the page
  frameTimes: [], // performance.now() of each camera frame shown
  mapTimes: [], // performance.now() of each map redraw that drew a new state
  bevTimes: [], // performance.now() of each BEV image shown (bev perception mode)
  statesReceived: 0,
  framesReceived: 0,
  reconnects: 0,
};

const roc = {
  clientId, token, metrics,
  ws: null, connected: false, hello: null, state: null, helm: null, you: null,
  events: [], alarms: [], plan: null, mode: 'live',
  send(msg) {
    if (this.ws && this.ws.readyState === WebSocket.OPEN) {
      this.ws.send(JSON.stringify(msg));
      return true;
    }
    return false;
  },
  get atHelm() { return this.helm !== null && this.helm.yours === true; },
};
window.__roc = roc;

function keep(arr, v, n = 2000) {
  arr.push(v);
  if (arr.length > n) arr.splice(0, arr.length - n);
}

// painted: the DOM change of this task is on screen at the next animation frame
function afterPaint(fn) {
  requestAnimationFrame(() => setTimeout(fn, 0));
}

let panels, map, stick, replayBar;
let cameraUrl = null;
let selectorUrl = null;

function onBinary(buf) {
  const dv = new DataView(buf);
  const n = dv.getUint32(0);
  const header = JSON.parse(new TextDecoder().decode(new Uint8Array(buf, 4, n)));
  const bytes = new Uint8Array(buf, 4 + n);
  const blob = new Blob([bytes], {type: header.mime || 'image/jpeg'});
  const url = URL.createObjectURL(blob);
  if (header.kind === 'bev') {
    keep(metrics.bevTimes, performance.now());
    map.setBev(url, header);
    return;
  }
  if (header.kind === 'selector_view') {
    if (selectorUrl) URL.revokeObjectURL(selectorUrl);
    selectorUrl = url;
    panels.selectorView(url, header);
    return;
  }
  metrics.framesReceived++;
  showFrame({url, header, bytes});
}

// The camera image: one frame decoding at a time, the newest waiting (older waiting ones are dropped),
// so a slow decode shows fewer frames, never none (a src replaced before it loaded never shows).
let loading = null;
let waiting = null;
function showFrame(f) {
  if (loading) {
    if (waiting) URL.revokeObjectURL(waiting.url);
    waiting = f;
    return;
  }
  loading = f;
  const img = document.getElementById('camera');
  const done = () => {
    if (cameraUrl && cameraUrl !== f.url) URL.revokeObjectURL(cameraUrl);
    cameraUrl = f.url;
    keep(metrics.frameTimes, performance.now());
    loading = null;
    if (waiting) { const w = waiting; waiting = null; showFrame(w); }
  };
  img.onload = done;
  img.onerror = done;
  const header = f.header;
  img.dataset.seq = String(header.seq);
  img.dataset.t = String(header.t);
  img.dataset.file = header.file || '';
  img.src = f.url;
  document.getElementById('camera-meta').textContent =
    `camera t = ${header.t.toFixed(1)} s` + (header.file ? `  (${header.file})` : '');
  const bytes = f.bytes;
  if (roc.mode === 'replay' && crypto.subtle) {
    crypto.subtle.digest('SHA-256', bytes).then((d) => {
      img.dataset.sha256 = [...new Uint8Array(d)].map((b) => b.toString(16).padStart(2, '0')).join('');
    });
  }
}

function onMessage(msg) {
  switch (msg.type) {
    case 'hello':
      roc.hello = msg;
      roc.mode = msg.mode;
      roc.you = msg.you;
      roc.events = msg.events || [];
      roc.alarms = msg.alarms || [];
      roc.plan = msg.plan;
      document.body.dataset.mode = msg.mode;
      map.setStatic(msg.static);
      map.setPlan(msg.plan);
      map.setTrack(msg.track || []);
      panels.setStatic(msg.static, msg.mode);
      panels.setEvents(roc.events);
      panels.setAlarms(roc.alarms);
      if (msg.mode === 'replay') replayBar.setup(msg);
      break;
    case 'state': {
      metrics.statesReceived++;
      roc.state = msg;
      panels.state(msg);
      if (msg.tw) keep(metrics.stateRecvMs, Date.now() - msg.tw);
      map.state(msg, roc.mode === 'replay');
      if (msg.tw) afterPaint(() => keep(metrics.stateLatencyMs, Date.now() - msg.tw));
      if (roc.mode === 'replay') replayBar.showState(msg);
      break;
    }
    case 'events':
      if (msg.tw) keep(metrics.eventRecvMs, Date.now() - msg.tw);
      for (const e of msg.events) roc.events.push(e);
      panels.addEvents(msg.events);
      if (msg.tw) afterPaint(() => keep(metrics.eventLatencyMs, Date.now() - msg.tw));
      break;
    case 'alarms':
      roc.alarms = msg.alarms;
      panels.setAlarms(msg.alarms);
      break;
    case 'plan':
      roc.plan = msg;
      map.setPlan(msg);
      break;
    case 'helm':
      roc.helm = msg;
      panels.helm(msg);
      stick.setEnabled(msg.yours === true);
      break;
    case 'notice':
      panels.notice(msg.text, msg.level);
      break;
    case 'pong':
      break;
    default:
      break;
  }
}

let delay = 500;
function connect() {
  const proto = location.protocol === 'https:' ? 'wss' : 'ws';
  const q = token ? `?token=${encodeURIComponent(token)}` : '';
  const ws = new WebSocket(`${proto}://${location.host}/ws${q}`);
  ws.binaryType = 'arraybuffer';
  roc.ws = ws;
  panels.connection('connecting');
  ws.onopen = () => {
    roc.connected = true;
    delay = 500;
    panels.connection('connected');
    roc.send({type: 'hello', client: clientId});
  };
  ws.onmessage = (ev) => {
    if (typeof ev.data === 'string') onMessage(JSON.parse(ev.data));
    else onBinary(ev.data);
  };
  ws.onclose = (ev) => {
    roc.connected = false;
    roc.helm = null;
    stick.setEnabled(false);
    panels.helm(null);
    if (ev.code === 4401 || ev.code === 4403) {
      panels.connection(`refused: ${ev.reason || ev.code}`);
      return; // a wrong token does not get better by retrying
    }
    metrics.reconnects++;
    panels.connection(`reconnecting in ${(delay / 1000).toFixed(1)} s`);
    setTimeout(connect, delay);
    delay = Math.min(5000, delay * 2);
  };
}

function init() {
  map = new MapView(document.getElementById('map'), document.getElementById('bev'));
  map.onDraw = () => keep(metrics.mapTimes, performance.now());
  panels = new Panels(roc);
  stick = new Stick(roc, document.getElementById('pad'), document.getElementById('yaw'));
  replayBar = new ReplayBar(roc);
  panels.bind({
    takeHelm: () => roc.send({type: 'take_helm'}),
    releaseHelm: () => roc.send({type: 'release_helm'}),
    raiseAlert: (on) => roc.send({type: 'alert', raise: on}),
    ack: (id) => roc.send({type: 'ack', id}),
    pause: () => roc.send({type: 'pause'}),
    resume: () => roc.send({type: 'resume'}),
    step: () => roc.send({type: 'step', n: 1}),
    theme: (name) => map.themeChanged(name),
  });
  connect();
  setInterval(() => roc.send({type: 'ping', tc: Date.now()}), 5000);
}

if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', init);
else init();
