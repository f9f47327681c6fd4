// The banner, the selector panel, the alarm list, the controls and the event log.
//
// Element ids are the page's public surface (the tests read them): #mode,
// #operator-weight, #autonomy-weight, #alpha, #order, #sim-time, #helm-status,
// #selector-name, #decision, #countdown, #alarms, #events.

const SEVERITY_TYPE = {alarm: 'alarm', warning: 'warning', caution: 'caution'};

function fmt(x, d = 2) { return (x === null || x === undefined || Number.isNaN(x)) ? '-' : Number(x).toFixed(d); }
function $(id) { return document.getElementById(id); }
function esc(s) { return String(s ?? '').replace(/[&<>"]/g, (c) => ({'&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;'}[c])); }

export class Panels {
  constructor(roc) {
    this.roc = roc;
    this.decision = null;
    this.staticInfo = null;
    this.noticeTimer = null;
    roc.notice = (t) => this.notice(t, 'info');
  }

  bind(actions) {
    this.actions = actions;
    $('take-helm').addEventListener('click', () => (this.roc.atHelm ? actions.releaseHelm() : actions.takeHelm()));
    $('raise-alert').addEventListener('click', () => {
      if (!this.roc.atHelm) { this.notice('take the helm to raise the alert', 'info'); return; }
      actions.raiseAlert(!(this.roc.state && this.roc.state.manual_alert));
    });
    $('pause').addEventListener('click', () => (this.roc.state && this.roc.state.paused ? actions.resume() : actions.pause()));
    $('step').addEventListener('click', () => actions.step());
    const theme = $('theme');
    const saved = localStorage.getItem('roc-theme');
    if (saved) this.setTheme(saved);
    theme.addEventListener('value', (e) => this.setTheme(e.detail?.value ?? theme.value));
    for (const opt of theme.querySelectorAll('obc-toggle-button-option')) {
      opt.addEventListener('click', () => this.setTheme(opt.value));
    }
  }

  setTheme(name) {
    if (!['day', 'dusk', 'night', 'bright'].includes(name)) return;
    document.documentElement.dataset.obcTheme = name;
    localStorage.setItem('roc-theme', name);
    const theme = $('theme');
    if (theme.value !== name) theme.value = name;
    this.actions?.theme(name);
  }

  setStatic(s, mode) {
    this.staticInfo = s;
    const top = $('topbar');
    top.pageName = `${s.scenario}${mode === 'replay' ? ' (replay)' : ''}`;
    const sel = s.selector || {};
    $('selector-name').textContent = sel.name || 'unknown';
    $('selector-detail').textContent = sel.detail || '';
    $('selector-name').dataset.kind = sel.kind || '';
    document.body.classList.toggle('replay', mode === 'replay');
  }

  connection(text) {
    $('connection').textContent = text;
    $('connection').dataset.status = text.startsWith('connected') ? 'ok' : 'down';
  }

  // a DOM write only when the value changed: an unchanged write still costs a style recalculation
  // of the page (the OpenBridge style sheet is large), at 20 states a second
  put(id, prop, value) {
    const key = id + '.' + prop;
    if (this.shown[key] === value) return;
    this.shown[key] = value;
    const el = $(id);
    if (prop === 'text') el.textContent = value;
    else if (prop.startsWith('data-')) el.dataset[prop.slice(5)] = value;
    else if (prop === 'width') el.style.width = value;
    else el[prop] = value;
  }

  state(st) {
    if (!this.shown) this.shown = {};
    const mode = st.mode;
    this.put('mode', 'text', mode);
    if (document.body.dataset.rocMode !== mode) document.body.dataset.rocMode = mode;
    const hw = st.joystick_active ? st.human_weight : 0;
    this.put('operator-weight', 'text', fmt(hw));
    this.put('autonomy-weight', 'text', fmt(st.autonomy_weight));
    this.put('alpha', 'text', fmt(st.alpha));
    this.put('alpha-bar', 'width', `${Math.round(100 * st.alpha)}%`);
    this.put('order', 'text', st.order_text);
    this.put('sim-time', 'text', `t ${fmt(st.t, 1)} / ${fmt(st.duration_s, 0)} s`);
    const speed = Math.hypot(st.x[3], st.x[4]) / 0.514444;
    this.put('sog', 'value', Math.round(speed * 10) / 10);
    this.put('hdg', 'value', Math.round((((st.x[2] * 180 / Math.PI) % 360 + 360) % 360) * 2) / 2);
    const run = st.replay ? 'replay' : (st.finished ? 'run ended' : (st.paused ? 'PAUSED' : `x${fmt(st.speed, 1)}`));
    this.put('run-state', 'text', run);
    this.put('pause', 'text', st.paused ? 'Resume' : 'Pause');
    this.put('step', 'disabled', !st.paused);
    this.put('gate', 'text', st.gate);
    this.put('viewers', 'text', st.viewers === undefined ? '' : `${st.viewers} viewer${st.viewers === 1 ? '' : 's'}`);
    this.put('raise-alert', 'text', st.manual_alert ? 'Clear hand alert' : 'Raise alert');
    // countdown of the decision latency (loop time)
    if (st.t_decision !== null && st.t_decision !== undefined && !st.decided) {
      const left = Math.max(0, st.t_decision - st.t);
      this.put('countdown', 'text', `decision in ${left.toFixed(1)} s`);
      this.put('countdown', 'data-state', 'pending');
    } else if (st.decided) {
      this.put('countdown', 'text', 'decided');
      this.put('countdown', 'data-state', 'decided');
    } else {
      this.put('countdown', 'text', 'no alert');
      this.put('countdown', 'data-state', 'idle');
    }
    if (st.replay) this.showDecisionAt(st.t);
  }

  helm(h) {
    const s = $('helm-status');
    const btn = $('take-helm');
    if (!h) {
      s.textContent = 'not connected';
      btn.textContent = 'Take helm';
      return;
    }
    if (h.yours) s.textContent = 'YOU HAVE THE HELM';
    else if (h.holder !== null) s.textContent = `viewer ${h.holder} has the helm`;
    else s.textContent = 'nobody at the helm';
    s.dataset.yours = h.yours ? 'yes' : 'no';
    btn.textContent = h.yours ? 'Release helm' : 'Take helm';
    if (h.reason && h.reason.startsWith('refused')) this.notice(h.reason, 'warning');
  }

  notice(text, level = 'info') {
    const n = $('notice');
    n.textContent = text;
    n.dataset.level = level;
    n.hidden = false;
    clearTimeout(this.noticeTimer);
    this.noticeTimer = setTimeout(() => { n.hidden = true; }, 4000);
  }

  selectorView(url, header) {
    const img = $('selector-view');
    img.src = url;
    img.hidden = false;
    img.title = `the frame the selector was given at t = ${fmt(header.t, 1)} s (K = ${header.K ?? '?'})`;
  }

  // ---------------------------------------------------------------- events and the decision
  setEvents(events) {
    $('events').innerHTML = '';
    this.decision = null;
    this.allEvents = events.slice();
    this.addEvents(events, true);
  }

  addEvents(events, initial = false) {
    if (!initial) this.allEvents = (this.allEvents || []).concat(events);
    const list = $('events');
    for (const e of events) {
      const li = document.createElement('li');
      li.dataset.event = e.event;
      li.dataset.t = e.t;
      li.textContent = `${fmt(e.t, 2)} s  ${e.event.replaceAll('_', ' ')}` + (e.cause ? ` (${e.cause})` : '');
      list.prepend(li);
      if (e.event === 'decision' && !this.roc.hello?.mode?.startsWith('replay')) this.showDecision(e);
    }
    while (list.children.length > 200) list.lastChild.remove();
    if (this.roc.mode === 'replay' && this.roc.state) this.filterEvents(this.roc.state.t);
  }

  filterEvents(t) {
    for (const li of $('events').children) li.hidden = Number(li.dataset.t) > t + 1e-6;
  }

  showDecisionAt(t) {
    const d = (this.allEvents || []).filter((e) => e.event === 'decision' && e.t <= t + 1e-6).pop();
    if (d !== this.decision) {
      if (d) this.showDecision(d);
      else { this.decision = null; $('decision').textContent = 'no decision yet'; $('rationale').innerHTML = ''; }
    }
    this.filterEvents(t);
  }

  showDecision(e) {
    this.decision = e;
    const what = e.choice_id === 0 ? 'keep station (0)' : `path ${e.choice_id}`;
    $('decision').textContent = `${what} by ${e.selector}, latency ${fmt(e.latency_s, 1)} s` +
      (e.fallback_reason ? ` (fallback: ${e.fallback_reason})` : '');
    $('decision').dataset.choice = String(e.choice_id);
    const rows = [['see', e.see], ['implications', e.implications], ['action', e.action],
      ['confidence', e.confidence === null || e.confidence === undefined ? null : fmt(e.confidence, 2)]];
    $('rationale').innerHTML = rows.filter(([, v]) => v !== null && v !== undefined && v !== '')
      .map(([k, v]) => `<dt>${k}</dt><dd>${esc(v)}</dd>`).join('') ||
      '<dt>rationale</dt><dd>this selector gives none (an offline selector decides by rule)</dd>';
  }

  // ---------------------------------------------------------------- alarms
  setAlarms(alarms) {
    const box = $('alarms');
    box.innerHTML = '';
    let unacked = 0, worst = null;
    const rank = {alarm: 3, warning: 2, caution: 1};
    for (const a of [...alarms].reverse()) {
      const item = document.createElement('obc-alert-menu-item');
      item.title = a.title;
      item.description = a.text;
      item.time = `${fmt(a.t, 1)} s`;
      item.status = a.acked ? 'acknowledged' : 'unacknowledged';
      item.size = 'double-line';
      item.dataset.id = a.id;
      item.dataset.acked = a.acked ? 'yes' : 'no';
      item.dataset.severity = a.severity;
      const icon = document.createElement('obc-alert-icon');
      icon.slot = 'alert-icon';
      icon.type = SEVERITY_TYPE[a.severity] || 'caution';
      icon.active = true;
      icon.acknowledged = a.acked;
      item.appendChild(icon);
      item.addEventListener('ack-click', () => {
        if (!this.roc.atHelm) { this.notice('take the helm to acknowledge', 'info'); return; }
        this.actions.ack(a.id);
      });
      box.appendChild(item);
      if (!a.acked) {
        unacked++;
        if (!worst || rank[a.severity] > rank[worst]) worst = a.severity;
      }
    }
    const btn = $('alert-count');
    btn.nAlerts = unacked;
    btn.counter = true;
    btn.alertType = worst ? SEVERITY_TYPE[worst] : undefined;
    btn.blinking = worst === 'alarm';
    $('alarm-summary').textContent = unacked ? `${unacked} unacknowledged` : 'all acknowledged';
  }
}
