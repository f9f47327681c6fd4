// Take-over inputs: keyboard, pointer/touch pad, yaw strip and the Gamepad API.
//
// The stick is a deflection (surge, sway, yaw) in [-1, 1]^3 in the body
// frame: surge forward, sway to starboard, yaw clockwise. While the page
// holds the helm it sends the stick every 40 ms (25 Hz: the server's
// joystick stays fresh), and at once on every key change, stamped with the
// browser time of the key event (tc) so the server can measure key -> loop.
//
// Keys: W / ArrowUp surge ahead, S / ArrowDown astern, A / ArrowLeft sway to
// port, D / ArrowRight to starboard, Q yaw to port, E to starboard; each key
// deflects 0.5, with Shift 1.0. The pad: drag inside it (the centre is
// neutral, it springs back on release); the yaw strip likewise. A gamepad:
// left stick surge/sway, right stick x (axis 2) yaw, dead zone 0.08.

const KEYS = {
  KeyW: [0, +1], ArrowUp: [0, +1], KeyS: [0, -1], ArrowDown: [0, -1],
  KeyD: [1, +1], ArrowRight: [1, +1], KeyA: [1, -1], ArrowLeft: [1, -1],
  KeyE: [2, +1], KeyQ: [2, -1],
};
const KEY_DEFLECTION = 0.5;
const PERIOD_MS = 40;
const DEAD_ZONE = 0.08;

function clamp(v) { return Math.max(-1, Math.min(1, v)); }

export class Stick {
  constructor(roc, pad, yaw) {
    this.roc = roc;
    this.pad = pad;
    this.yawStrip = yaw;
    this.enabled = false;
    this.seq = 0;
    this.down = new Map(); // key code -> shift held
    this.pointer = null; // [surge, sway] from the pad while dragged
    this.pointerYaw = null;
    this.lastSent = null;
    this.source = 'none';
    this.knob = pad.querySelector('.knob');
    this.yawKnob = yaw.querySelector('.knob');
    window.addEventListener('keydown', (e) => this.key(e, true));
    window.addEventListener('keyup', (e) => this.key(e, false));
    window.addEventListener('blur', () => { this.down.clear(); this.send(null); });
    this.dragPad(pad, (x, y) => { this.pointer = [-y, x]; }, () => { this.pointer = null; });
    this.dragPad(yaw, (x) => { this.pointerYaw = x; }, () => { this.pointerYaw = null; });
    setInterval(() => this.tick(), PERIOD_MS);
  }

  setEnabled(on) {
    this.enabled = on;
    document.body.classList.toggle('at-helm', on);
    if (!on) {
      this.down.clear();
      this.pointer = null;
      this.pointerYaw = null;
      this.draw([0, 0, 0]);
    }
  }

  key(e, isDown) {
    const k = KEYS[e.code];
    if (!k || e.target.closest?.('input,textarea,select')) return;
    if (!this.enabled) {
      if (isDown && !e.repeat) this.roc.notice?.('take the helm to command');
      return;
    }
    e.preventDefault();
    if (isDown) {
      if (e.repeat && this.down.has(e.code)) return;
      this.down.set(e.code, e.shiftKey);
    } else {
      this.down.delete(e.code);
    }
    this.send(performance.timeOrigin + e.timeStamp);
  }

  dragPad(el, move, end) {
    const at = (e) => {
      const r = el.getBoundingClientRect();
      const x = clamp(((e.clientX - r.left) / r.width) * 2 - 1);
      const y = clamp(((e.clientY - r.top) / r.height) * 2 - 1);
      return [x, y];
    };
    el.addEventListener('pointerdown', (e) => {
      if (!this.enabled) return;
      el.setPointerCapture(e.pointerId);
      move(...at(e));
      this.send(performance.timeOrigin + e.timeStamp);
    });
    el.addEventListener('pointermove', (e) => {
      if (!this.enabled || !el.hasPointerCapture(e.pointerId)) return;
      move(...at(e));
    });
    const stop = (e) => {
      if (el.hasPointerCapture?.(e.pointerId)) el.releasePointerCapture(e.pointerId);
      end();
      this.send(performance.timeOrigin + e.timeStamp);
    };
    el.addEventListener('pointerup', stop);
    el.addEventListener('pointercancel', stop);
  }

  gamepad() {
    const pads = navigator.getGamepads ? navigator.getGamepads() : [];
    for (const gp of pads) {
      if (!gp || !gp.connected) continue;
      const a = (i) => (Math.abs(gp.axes[i] || 0) > DEAD_ZONE ? gp.axes[i] : 0);
      const v = [-a(1), a(0), a(2)];
      if (v.some((x) => x !== 0)) return v;
    }
    return null;
  }

  value() {
    const gp = this.gamepad();
    if (gp) return [gp.map(clamp), 'gamepad'];
    if (this.pointer || this.pointerYaw !== null) {
      const p = this.pointer || [0, 0];
      return [[p[0], p[1], this.pointerYaw ?? 0].map(clamp), 'pointer'];
    }
    const v = [0, 0, 0];
    for (const [code, shift] of this.down) {
      const [axis, sign] = KEYS[code];
      v[axis] += sign * (shift ? 1.0 : KEY_DEFLECTION);
    }
    return [v.map(clamp), this.down.size ? 'keyboard' : 'none'];
  }

  draw(v) {
    this.knob.style.transform = `translate(${v[1] * 50}%, ${-v[0] * 50}%)`;
    this.yawKnob.style.transform = `translateX(${v[2] * 50}%)`;
    const out = document.getElementById('stick-value');
    if (out) out.textContent = `surge ${v[0].toFixed(2)}  sway ${v[1].toFixed(2)}  yaw ${v[2].toFixed(2)}`;
  }

  send(tc) {
    if (!this.enabled) return;
    const [v, src] = this.value();
    this.draw(v);
    const msg = {type: 'input', seq: this.seq++, surge: v[0], sway: v[1], yaw: v[2], src};
    if (tc) msg.tc = tc;
    this.roc.send(msg);
    this.lastSent = v;
  }

  tick() {
    if (this.enabled) this.send(null);
  }
}
