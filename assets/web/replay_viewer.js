(function () {
  'use strict';
  const D = JSON.parse(document.getElementById('evoball-replay-data').textContent);
  const Q = new URLSearchParams(location.search);
  const qnum = (k, d) => { const v = parseFloat(Q.get(k)); return Number.isFinite(v) ? v : d; };
  const S = 600, M = 14;  // pixels per metre, wall band in pixels
  const P = D.pitch;
  const W = Math.round(P.length_m * S) + 2 * M, H = Math.round(P.width_m * S) + 2 * M;
  const C = {wall: '#1d4a2a', floor: '#bcd9a8', spot: '#f8f8f8', black: '#000000',
             blue: '#1f3fd0', robot: '#d42a2a', robotEdge: '#3c0000', heading: '#ffffff',
             ball: '#e4f01e', ballEdge: '#6b7000', path: '#303030', dash: '#202020',
             ghost: 'rgba(0,0,0,0.16)', ballPath: '#8d8a00', fov: 'rgba(255,255,255,0.75)'};
  const PX = 6, STRIP_H = 40, HIST_PX = 4;
  const st = {step: Math.max(0, Math.round(qnum('t', 0))), playing: Q.get('play') === '1',
              speed: Math.max(0.1, qnum('speed', D.speed_sps)),
              stop: Q.has('stop') ? Math.round(qnum('stop', 0)) : -1,
              dash: Math.max(1, Math.round(qnum('dash', D.dash_every))), acc: 0, last: 0};
  const root = document.getElementById('evoball-replay');
  const px = x => M + x * S, py = y => M + (P.width_m - y) * S;
  const el = (tag, cls, parent) => { const e = document.createElement(tag);
    if (cls) e.className = cls; if (parent) parent.appendChild(e); return e; };
  const decode = b64 => { const s = atob(b64); const a = new Uint8Array(s.length);
    for (let i = 0; i < s.length; ++i) a[i] = s.charCodeAt(i); return a; };

  // Controls.
  const bar = el('div', 'evr-controls', root);
  const playBtn = el('button', '', bar);
  const backBtn = el('button', '', bar); backBtn.textContent = '\u25c0 step';
  const fwdBtn = el('button', '', bar); fwdBtn.textContent = 'step \u25b6';
  const slider = el('input', '', bar); slider.type = 'range'; slider.min = 0; slider.id = 'evr-slider';
  const stepLabel = el('span', '', bar);
  const speedLabel = el('label', '', bar); speedLabel.textContent = 'speed ';
  const speedSel = el('select', '', speedLabel);
  const speeds = [1, 2, 5, 10, 25, 50, 100];
  if (!speeds.includes(st.speed)) speeds.push(st.speed);
  speeds.sort((a, b) => a - b);
  for (const s of speeds) { const o = el('option', '', speedSel); o.value = s;
    o.textContent = s + ' steps/s' + (s === 1 / D.step_s ? ' (real time)' : ''); }
  speedSel.value = st.speed;
  const dashLabel = el('label', '', bar); dashLabel.textContent = 'dash every ';
  const dashIn = el('input', '', dashLabel); dashIn.type = 'number'; dashIn.min = 1;
  dashIn.max = 100; dashIn.value = st.dash; dashIn.style.width = '4em';
  el('span', '', dashLabel).textContent = ' steps';

  // Panels.
  const panelsDiv = el('div', 'evr-panels', root);
  const qtrial = Math.max(0, Math.round(qnum('trial', 0)));
  const panels = D.tracks.map((tk, ti) => {
    const p = {tk: tk, trial: Math.min(qtrial, tk.trials.length - 1), hist: null, frames: null};
    const div = el('div', 'evr-panel', panelsDiv); div.id = 'evr-panel-' + ti;
    el('h3', '', div).textContent = tk.label;
    el('div', 'evr-meta', div).textContent = tk.task + ' \u00b7 backend ' + tk.backend +
        ' \u00b7 seed ' + tk.seed + ' \u00b7 combined fitness ' + tk.fitness;
    const selLabel = el('label', 'evr-meta', div); selLabel.textContent = 'trial ';
    p.sel = el('select', '', selLabel);
    tk.trials.forEach((t, i) => { const o = el('option', '', p.sel); o.value = i;
      o.textContent = 'trial ' + t.trial + ' (start ' + t.start + ', repeat ' + t.repeat + ', ' +
          (t.x.length - 1) + ' steps, fitness ' + t.fit[t.fit.length - 1] + ')'; });
    p.sel.value = p.trial;
    p.sel.onchange = () => { p.trial = +p.sel.value; p.hist = null; p.frames = null; setMax(); draw(); };
    p.pitch = el('canvas', '', div); p.pitch.width = W; p.pitch.height = H;
    p.pitch.className = 'evr-pitch';
    el('div', 'evr-strip-label', div).textContent = tk.pixels ?
        'camera (' + tk.pixels + ' pixels, left = robot\'s left; \u25bc ball position output)' :
        'camera: no frames in this page';
    p.now = el('canvas', '', div);
    p.now.width = 64 * PX;
    p.now.height = STRIP_H + 10;
    el('div', 'evr-strip-label', div).textContent = 'every step (top = step 0; red: now)';
    const cam = el('div', 'evr-cam', div);
    p.histC = el('canvas', '', cam);
    p.histC.width = 64 * HIST_PX;
    p.histC.onclick = e => {
      const r = p.histC.getBoundingClientRect();
      const n = p.cur().x.length;
      st.step = Math.max(0, Math.min(maxStep(), n - 1, Math.floor((e.clientY - r.top) / p.rowH)));
      draw();
    };
    p.read = el('pre', 'evr-readout', cam);
    p.cur = () => p.tk.trials[p.trial];
    return p;
  });

  const maxStep = () => Math.max(...panels.map(p => p.cur().x.length - 1));
  function setMax() { slider.max = maxStep(); if (st.step > maxStep()) st.step = maxStep(); }

  function disc(ctx, x, y, r, fill, edge) {
    ctx.beginPath(); ctx.arc(x, y, r, 0, 2 * Math.PI); ctx.fillStyle = fill; ctx.fill();
    if (edge) { ctx.lineWidth = 1.5; ctx.strokeStyle = edge; ctx.stroke(); }
  }

  function drawPitch(p, k) {
    const ctx = p.pitch.getContext('2d'), t = p.cur();
    ctx.setLineDash([]);
    ctx.fillStyle = C.wall; ctx.fillRect(0, 0, W, H);
    ctx.fillStyle = C.floor; ctx.fillRect(M, M, P.length_m * S, P.width_m * S);
    const n = Math.round(P.goal_width_m / P.goal_stripe_m);
    const y0 = P.goal_centre_y_m - P.goal_width_m / 2;
    for (let i = 0; i < n; ++i) {
      ctx.fillStyle = ((i % 2 === 0) === P.goal_starts_black) ? C.black : C.blue;
      const ya = y0 + i * P.goal_stripe_m;
      ctx.fillRect(px(P.length_m), py(ya + P.goal_stripe_m), M, P.goal_stripe_m * S);
    }
    disc(ctx, px(P.spot[0]), py(P.spot[1]), 4, C.spot, null);
    const r = D.robot_radius_m * S, n1 = t.x.length, kk = Math.min(k, n1 - 1);
    const line = (xs, ys, from, to, color, width, dash) => {
      ctx.beginPath(); ctx.setLineDash(dash); ctx.lineWidth = width; ctx.strokeStyle = color;
      for (let i = from; i <= to; ++i) { if (i === from) ctx.moveTo(px(xs[i]), py(ys[i]));
        else ctx.lineTo(px(xs[i]), py(ys[i])); }
      ctx.stroke(); ctx.setLineDash([]);
    };
    line(t.x, t.y, 0, n1 - 1, C.ghost, 1, []);
    line(t.bx, t.by, 0, n1 - 1, C.ghost, 1, [3, 3]);
    line(t.x, t.y, 0, kk, C.path, 1.2, []);
    line(t.bx, t.by, 0, kk, C.ballPath, 1.5, [4, 3]);
    ctx.lineWidth = 1.5; ctx.strokeStyle = C.dash;
    for (let i = 0; i <= kk; i += st.dash) {
      const cx = px(t.x[i]), cy = py(t.y[i]), s = Math.sin(t.th[i]), c = Math.cos(t.th[i]);
      ctx.beginPath(); ctx.moveTo(cx - s * r, cy - c * r); ctx.lineTo(cx + s * r, cy + c * r);
      ctx.stroke();
    }
    const x = t.x[kk], y = t.y[kk], th = t.th[kk];
    const camx = x + D.camera_forward_m * Math.cos(th), camy = y + D.camera_forward_m * Math.sin(th);
    ctx.strokeStyle = C.fov; ctx.lineWidth = 1;
    for (const a of [th + D.fov_deg * Math.PI / 360, th - D.fov_deg * Math.PI / 360]) {
      ctx.beginPath(); ctx.moveTo(px(camx), py(camy));
      ctx.lineTo(px(camx + 0.15 * Math.cos(a)), py(camy + 0.15 * Math.sin(a))); ctx.stroke();
    }
    disc(ctx, px(t.bx[kk]), py(t.by[kk]), D.ball_radius_m * S, C.ball, C.ballEdge);
    const contact = t.c[kk] & 1 ? '#ff9900' : C.robotEdge;
    disc(ctx, px(x), py(y), r, C.robot, contact);
    ctx.beginPath(); ctx.moveTo(px(x), py(y));
    ctx.lineTo(px(x + 0.95 * D.robot_radius_m * Math.cos(th)),
               py(y + 0.95 * D.robot_radius_m * Math.sin(th)));
    ctx.lineWidth = 2.5; ctx.strokeStyle = C.heading; ctx.stroke();
  }

  function drawCamera(p, k) {
    const t = p.cur(), tk = p.tk, n1 = t.x.length, kk = Math.min(k, n1 - 1);
    const ctx = p.now.getContext('2d');
    ctx.fillStyle = '#ffffff'; ctx.fillRect(0, 0, p.now.width, p.now.height);
    if (!tk.pixels) { ctx.fillStyle = '#888'; ctx.fillText('no camera frames', 8, 30); }
    else {
      if (!p.frames) p.frames = decode(t.cam);
      const w = 64 * PX / tk.pixels;
      for (let i = 0; i < tk.pixels; ++i) {
        const v = p.frames[kk * tk.pixels + i];
        ctx.fillStyle = 'rgb(' + v + ',' + v + ',' + v + ')';
        ctx.fillRect(i * w, 10, w, STRIP_H);
      }
      if (t.bd[kk] > 0.5) {
        const xb = t.bp[kk] * 64 * PX;
        ctx.beginPath(); ctx.moveTo(xb - 5, 0); ctx.lineTo(xb + 5, 0); ctx.lineTo(xb, 9);
        ctx.closePath(); ctx.fillStyle = '#d42a2a'; ctx.fill();
      }
    }
    // History: one row per step.
    const rowH = Math.max(1, Math.min(3, Math.floor(600 / n1))); p.rowH = rowH;
    if (!p.hist) {
      p.hist = document.createElement('canvas'); p.hist.width = p.histC.width;
      p.hist.height = n1 * rowH;
      const hc = p.hist.getContext('2d');
      hc.fillStyle = '#ffffff'; hc.fillRect(0, 0, p.hist.width, p.hist.height);
      if (tk.pixels) {
        if (!p.frames) p.frames = decode(t.cam);
        const w = p.hist.width / tk.pixels;
        for (let s = 0; s < n1; ++s) for (let i = 0; i < tk.pixels; ++i) {
          const v = p.frames[s * tk.pixels + i];
          hc.fillStyle = 'rgb(' + v + ',' + v + ',' + v + ')';
          hc.fillRect(i * w, s * rowH, w, rowH);
        }
      }
      p.histC.height = p.hist.height;
    }
    const hctx = p.histC.getContext('2d');
    hctx.drawImage(p.hist, 0, 0);
    hctx.fillStyle = '#ff2020'; hctx.fillRect(0, kk * rowH, p.histC.width, Math.max(1, rowH));

    const lv = i => D.speed_levels_mps[i] * 1000;
    const fmt = (v, d) => (+v).toFixed(d);
    const cn = t.c[kk], names = [];
    if (cn & 1) names.push('robot-wall'); if (cn & 2) names.push('robot-ball');
    if (cn & 4) names.push('ball-wall'); if (cn & 8) names.push('ball-in-goal');
    const ir = [];
    for (let i = 0; i < 8; ++i) ir.push(fmt(t.ir[kk * 8 + i], 2));
    p.read.textContent =
        'step ' + kk + ' / ' + (n1 - 1) + (k > n1 - 1 ? ' (trial ended)' : '') +
        '   t = ' + fmt(kk * D.step_s, 1) + ' s\n' +
        'robot  x ' + fmt(t.x[kk] * 1000, 1) + ' mm  y ' + fmt(t.y[kk] * 1000, 1) +
        ' mm\n       heading ' + fmt(t.th[kk] * 180 / Math.PI, 1) + '\u00b0\n' +
        'ball   x ' + fmt(t.bx[kk] * 1000, 1) + ' mm  y ' + fmt(t.by[kk] * 1000, 1) + ' mm\n' +
        '\nvirtual sensors  (geometry)\n' +
        '  ball detector   ' + fmt(t.bd[kk], 0) + '      ' + (t.gb[kk] ? 'seen' : '-') +
            ((t.bd[kk] > 0.5) !== (t.gb[kk] > 0) ? '  \u2260' : '') + '\n' +
        '  goal detector   ' + fmt(t.gd[kk], 0) + '      ' + (t.gg[kk] ? 'seen' : '-') +
            ((t.gd[kk] > 0.5) !== (t.gg[kk] > 0) ? '  \u2260' : '') + '\n' +
        '  ball position   ' + fmt(t.bp[kk], 3) + '  ' + fmt(t.gp[kk], 3) + '\n' +
        '  image class ' + D.classes[t.cls[kk]].replace(/ /g, '\n    ') + '\n' +
        'IR 0-3  ' + ir.slice(0, 4).join(' ') + '\nIR 4-7  ' + ir.slice(4).join(' ') + '\n' +
        '\nmotor command\n' +
        '  left  level ' + t.l[kk] + ' (' + fmt(lv(t.l[kk]), 0) + ' mm/s)\n' +
        '  right level ' + t.r[kk] + ' (' + fmt(lv(t.r[kk]), 0) + ' mm/s)\n' +
        'primitive ' + t.prim[kk] + '   fitness so far ' + fmt(t.fit[kk], 2) + '\n' +
        'contacts ' + (names.length ? names.join(', ') : '-');
  }

  function draw() {
    slider.value = st.step;
    stepLabel.textContent = 'step ' + st.step + ' / ' + maxStep();
    playBtn.textContent = st.playing ? '\u275a\u275a pause' : '\u25b6 play';
    for (const p of panels) { drawPitch(p, st.step); drawCamera(p, st.step); }
    document.body.setAttribute('data-step', st.step);
    document.body.setAttribute('data-playing', st.playing ? '1' : '0');
    document.title = D.title + ' \u00b7 step ' + st.step;
  }

  function tick() {
    if (!st.playing) return;
    const now = performance.now();
    st.acc += (now - st.last) * st.speed / 1000;
    st.last = now;
    let moved = false;
    while (st.acc >= 1 && st.playing) {
      st.acc -= 1;
      if (st.step >= maxStep()) { st.playing = false; break; }
      ++st.step; moved = true;
      if (st.step === st.stop) st.playing = false;
    }
    if (moved || !st.playing) draw();
    if (st.playing) setTimeout(tick, 15);
  }
  function play(on) {
    st.playing = on;
    if (on) { if (st.step >= maxStep()) st.step = 0; st.acc = 0; st.last = performance.now();
      setTimeout(tick, 15); }
    draw();
  }
  playBtn.onclick = () => play(!st.playing);
  backBtn.onclick = () => { st.playing = false; st.step = Math.max(0, st.step - 1); draw(); };
  fwdBtn.onclick = () => { st.playing = false; st.step = Math.min(maxStep(), st.step + 1); draw(); };
  slider.oninput = () => { st.step = +slider.value; draw(); };
  speedSel.onchange = () => { st.speed = +speedSel.value; };
  dashIn.onchange = () => { st.dash = Math.max(1, Math.round(+dashIn.value) || 1); draw(); };
  document.addEventListener('keydown', e => {
    if (e.target.tagName === 'INPUT' || e.target.tagName === 'SELECT') return;
    if (e.key === ' ') { play(!st.playing); e.preventDefault(); }
    else if (e.key === 'ArrowRight') fwdBtn.onclick();
    else if (e.key === 'ArrowLeft') backBtn.onclick();
  });
  setMax();
  if (st.step > maxStep()) st.step = maxStep();
  play(st.playing && st.step !== st.stop);
})();
