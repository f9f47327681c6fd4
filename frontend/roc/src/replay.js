// The replay bar: a time slider over the recorded run, play / pause and a playback speed.
//
// The page asks the server for the state at a time (seek); the answer is a
// state message and, when it changes, the newest frame at or before that
// time. While playing, the page advances its own time at the chosen speed
// and seeks every 50 ms at most.

export class ReplayBar {
  constructor(roc) {
    this.roc = roc;
    this.slider = document.getElementById('replay-slider');
    this.label = document.getElementById('replay-time');
    this.playBtn = document.getElementById('replay-play');
    this.speedSel = document.getElementById('replay-speed');
    this.t = 0;
    this.tEnd = 0;
    this.playing = false;
    this.lastSeek = 0;
    this.slider.addEventListener('input', () => this.seek(Number(this.slider.value), true));
    this.playBtn.addEventListener('click', () => this.toggle());
  }

  setup(hello) {
    document.getElementById('replay-bar').hidden = false;
    const s = hello.static;
    this.tEnd = s.duration_s;
    this.slider.min = 0;
    this.slider.max = String(this.tEnd);
    this.slider.step = String(s.dt_s || 0.05);
    const ticks = document.getElementById('replay-ticks');
    ticks.innerHTML = '';
    for (const f of hello.frames || []) {
      const o = document.createElement('option');
      o.value = String(f.t);
      ticks.appendChild(o);
    }
  }

  seek(t, fromSlider = false) {
    this.t = Math.max(0, Math.min(this.tEnd, t));
    if (!fromSlider) this.slider.value = String(this.t);
    this.roc.send({type: 'seek', t: this.t});
    this.lastSeek = performance.now();
  }

  showState(st) {
    this.label.textContent = `${st.t.toFixed(2)} / ${this.tEnd.toFixed(1)} s`;
  }

  toggle() {
    this.playing = !this.playing;
    this.playBtn.textContent = this.playing ? 'Pause' : 'Play';
    if (this.playing) {
      let last = performance.now();
      const run = () => {
        if (!this.playing) return;
        const now = performance.now();
        const speed = Number(this.speedSel.value) || 1;
        this.t += (now - last) / 1000 * speed;
        last = now;
        if (this.t >= this.tEnd) { this.t = this.tEnd; this.toggle(); }
        if (now - this.lastSeek >= 50) this.seek(this.t);
        requestAnimationFrame(run);
      };
      requestAnimationFrame(run);
    }
  }
}
