#include "report/replay_page.h"

#include <fmt/format.h>

#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>

#include "config/config_reader.h"
#include "config/render_config.h"
#include "config/world_config.h"
#include "core/error.h"
#include "core/rng.h"
#include "core/types.h"
#include "render/factory.h"
#include "world/visibility.h"

namespace evoball::report {

using config::ConfigReader;
namespace {

// A JSON string literal, safe inside a <script> element ("</" never appears).
std::string JsonString(std::string_view s) {
  const std::string json =
      nlohmann::json(std::string(s)).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string out;
  for (char c : json) out += c == '<' ? std::string("\\u003c") : std::string(1, c);
  return out;
}

// A number with at most `decimals` decimals, trailing zeros dropped ("0.25", "3", "-0.0001").
std::string Num(double v, int decimals) {
  std::string s = fmt::format("{:.{}f}", v, decimals);
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

template <typename Fn>
std::string Array(std::size_t n, Fn value) {
  std::string out = "[";
  for (std::size_t i = 0; i < n; ++i) {
    if (i) out += ',';
    out += value(i);
  }
  return out + "]";
}

// Inline style of the viewer.
constexpr std::string_view kViewerStyle = R"CSS(
<style>
.evr-controls{display:flex;flex-wrap:wrap;align-items:center;gap:10px;margin:8px 0 12px 0}
.evr-controls button{font:inherit;min-width:5.5em}
.evr-controls input[type=range]{width:420px}
.evr-panels{display:flex;flex-wrap:wrap;gap:24px;align-items:flex-start}
.evr-panel{border:1px solid #ccc;border-radius:6px;padding:8px;background:#fff;max-width:560px}
.evr-panel h3{margin:0 0 4px 0;font-size:15px;overflow-wrap:anywhere}
.evr-meta{color:#555;font-size:12px;margin-bottom:4px;overflow-wrap:anywhere}
.evr-panel canvas{display:block}
.evr-cam{display:flex;gap:10px;margin-top:8px;align-items:flex-start}
.evr-readout{font:12px/1.35 monospace;white-space:pre;margin:0}
.evr-strip-label{font-size:12px;color:#555;margin:6px 0 2px 0}
</style>
)CSS";

// The viewer's script: reads the JSON data element and draws every panel.
constexpr std::string_view kViewerScript = R"JS(
<script>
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
</script>
)JS";

}  // namespace

std::string HtmlEscape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string Base64(std::span<const std::uint8_t> bytes) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const std::uint32_t v = (bytes[i] << 16) | (bytes[i + 1] << 8) | bytes[i + 2];
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += kAlphabet[v & 63];
  }
  if (i + 1 == bytes.size()) {
    const std::uint32_t v = bytes[i] << 16;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += "==";
  } else if (i + 2 == bytes.size()) {
    const std::uint32_t v = (bytes[i] << 16) | (bytes[i + 1] << 8);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += '=';
  }
  return out;
}

void RenderReplayFrames(render::LineCamera& camera, const world::WorldParams& world,
                        const ReplayRenderOptions& options, ReplayTrack* track) {
  EVOBALL_CHECK(options.substeps >= 2, "need at least two substeps");
  const int pixels = camera.params().output_pixels;
  track->frame_pixels = pixels;
  track->frames.clear();
  render::Lighting lighting;
  lighting.level = options.light;
  render::Frame frame;
  std::vector<world::Substep> substeps(options.substeps);
  const double step_s = world.robot.control_step_s;
  for (const tasks::TrialRecord& trial : track->trajectory.trials) {
    std::vector<std::uint8_t> bytes;
    bytes.reserve(trial.points.size() * pixels);
    for (std::size_t i = 0; i < trial.points.size(); ++i) {
      const tasks::TrajectoryPoint& p = trial.points[i];
      Rng rng = Rng::Derive(options.seed, {0x5245504cULL, static_cast<std::uint64_t>(trial.trial),
                                           static_cast<std::uint64_t>(p.step)});  // "REPL"
      if (options.motion && i > 0) {
        const tasks::TrajectoryPoint& q = trial.points[i - 1];
        const double turn = WrapAngle(p.robot.theta - q.robot.theta);
        for (int k = 0; k < options.substeps; ++k) {
          const double s = static_cast<double>(k) / (options.substeps - 1);
          world::Substep& sub = substeps[k];
          sub.t_s = s * step_s;
          sub.robot = {q.robot.x + s * (p.robot.x - q.robot.x),
                       q.robot.y + s * (p.robot.y - q.robot.y), q.robot.theta + s * turn};
          sub.ball = q.ball + s * (p.ball - q.ball);
        }
        camera.RenderMotion(substeps, true, lighting, rng, &frame);
      } else {
        camera.Render(p.robot, &p.ball, lighting, rng, &frame);
      }
      EVOBALL_CHECK(static_cast<int>(frame.pixels.size()) == pixels, "frame size");
      bytes.insert(bytes.end(), frame.pixels.begin(), frame.pixels.end());
    }
    track->frames.push_back(std::move(bytes));
  }
}

ReplayScene LoadReplayScene(const std::string& config_path, const std::vector<std::string>& sets,
                            const std::string& appearance_path) {
  ReplayScene scene;
  config::ConfigReader root = config_path.empty() ? ConfigReader::FromString("{}", "--set")
                                                  : ConfigReader::FromFile(config_path);
  for (const std::string& s : sets) root.ApplyOverride(s);
  if (root.Has("world")) {
    config::ConfigReader section = root.Child("world");
    scene.world = config::ReadWorldParams(section);
  }
  if (root.Has("camera")) {
    config::ConfigReader section = root.Child("camera");
    config::ReadCameraConfig(section, &scene.camera, &scene.world.robot);
  }
  scene.appearance = config::LoadAppearance(appearance_path);
  return scene;
}

bool AddReplayFrames(const ReplayScene& scene, const ReplayRenderOptions& options,
                     std::vector<ReplayTrack>* tracks, std::string* why) {
  std::unique_ptr<render::LineCamera> camera;
  try {
    camera = render::MakeLineCamera(scene.camera, scene.world, scene.appearance);
  } catch (const render::RenderUnavailable& e) {
    if (why) *why = e.what();
    return false;
  }
  for (ReplayTrack& track : *tracks) RenderReplayFrames(*camera, scene.world, options, &track);
  return true;
}

std::string ReplayViewerHtml(const std::vector<ReplayTrack>& tracks,
                             const world::WorldParams& world, const ReplayOptions& options) {
  if (tracks.empty()) throw InputError("", 0, "", "replay: no trajectories");
  if (options.dash_every < 1)
    throw InputError("", 0, "--dash-every",
                     fmt::format("must be at least 1, got {}", options.dash_every));
  if (!(options.speed_sps > 0.0 && options.speed_sps <= 1000.0))
    throw InputError("", 0, "--speed",
                     fmt::format("must be in (0, 1000], got {}", options.speed_sps));
  const world::PitchParams& pitch = world.pitch;
  std::string data = "{";
  data += "\"title\":" + JsonString(options.title);
  data += fmt::format(
      ",\"pitch\":{{\"length_m\":{},\"width_m\":{},\"goal_width_m\":{},\"goal_stripe_m\":{},"
      "\"goal_centre_y_m\":{},\"spot\":[{},{}],\"goal_starts_black\":true}}",
      pitch.length_m, pitch.width_m, pitch.goal_width_m, pitch.goal_stripe_m,
      pitch.GoalCentre().y(), pitch.CentreSpot().x(), pitch.CentreSpot().y());
  data += fmt::format(
      ",\"robot_radius_m\":{},\"ball_radius_m\":{},\"fov_deg\":{},\"camera_forward_m\":{},"
      "\"step_s\":{},\"dash_every\":{},\"speed_sps\":{}",
      world.robot.radius_m, world.ball.radius_m, world.robot.camera_fov_deg,
      world.robot.camera_forward_m, world.robot.control_step_s, options.dash_every,
      options.speed_sps);
  data += ",\"speed_levels_mps\":" + Array(world::kNumSpeedLevels, [&](std::size_t i) {
            return Num(world.robot.LevelSpeed(static_cast<int>(i)), 6);
          });
  data += ",\"classes\":" + Array(world::NumImageClasses(), [](std::size_t i) {
            return JsonString(world::ImageClassName(static_cast<int>(i)));
          });
  data += ",\"tracks\":[";
  for (std::size_t ti = 0; ti < tracks.size(); ++ti) {
    const ReplayTrack& tk = tracks[ti];
    const io::TrajectoryFile& f = tk.trajectory;
    const std::string& file = f.name;
    if (f.trials.empty()) throw InputError(file, 0, "", "the trajectory has no trials");
    if (tk.frame_pixels != 0 && tk.frame_pixels != 16 && tk.frame_pixels != 32 &&
        tk.frame_pixels != 64)
      throw InputError(file, 0, "",
                       fmt::format("frame pixels {} is not 0, 16, 32 or 64", tk.frame_pixels));
    if (tk.frame_pixels != 0 && tk.frames.size() != f.trials.size())
      throw InputError(
          file, 0, "",
          fmt::format("{} camera frame sets for {} trials", tk.frames.size(), f.trials.size()));
    if (ti) data += ',';
    data += "{\"label\":" + JsonString(tk.label.empty() ? file : tk.label);
    data += ",\"source\":" + JsonString(file) + ",\"task\":" + JsonString(f.meta.task) +
            ",\"backend\":" + JsonString(f.meta.backend) +
            ",\"controller\":" + JsonString(f.meta.controller);
    data += fmt::format(",\"seed\":{},\"steps\":{},\"fitness\":{},\"pixels\":{},\"trials\":[",
                        f.meta.seed, f.meta.steps, Num(f.meta.fitness, 3), tk.frame_pixels);
    for (std::size_t r = 0; r < f.trials.size(); ++r) {
      const tasks::TrialRecord& t = f.trials[r];
      const auto& pts = t.points;
      const std::size_t n = pts.size();
      if (n == 0) throw InputError(file, 0, "", fmt::format("trial {} has no steps", t.trial));
      for (const tasks::TrajectoryPoint& p : pts)
        if (!std::isfinite(p.robot.x) || !std::isfinite(p.robot.y) ||
            !std::isfinite(p.robot.theta) || !std::isfinite(p.ball.x()) ||
            !std::isfinite(p.ball.y()))
          throw InputError(file, 0, "",
                           fmt::format("non-finite pose in trial {} step {}", t.trial, p.step));
      if (tk.frame_pixels != 0 && tk.frames[r].size() != n * tk.frame_pixels)
        throw InputError(file, 0, "",
                         fmt::format("trial {}: {} camera bytes for {} steps of {} pixels", t.trial,
                                     tk.frames[r].size(), n, tk.frame_pixels));
      if (r) data += ',';
      data += fmt::format("{{\"trial\":{},\"start\":{},\"repeat\":{}", t.trial, t.start, t.repeat);
      data += ",\"x\":" + Array(n, [&](std::size_t i) { return Num(pts[i].robot.x, 5); });
      data += ",\"y\":" + Array(n, [&](std::size_t i) { return Num(pts[i].robot.y, 5); });
      data += ",\"th\":" + Array(n, [&](std::size_t i) { return Num(pts[i].robot.theta, 4); });
      data += ",\"bx\":" + Array(n, [&](std::size_t i) { return Num(pts[i].ball.x(), 5); });
      data += ",\"by\":" + Array(n, [&](std::size_t i) { return Num(pts[i].ball.y(), 5); });
      data += ",\"bd\":" +
              Array(n, [&](std::size_t i) { return Num(pts[i].sensors.ball_detector, 3); });
      data += ",\"gd\":" +
              Array(n, [&](std::size_t i) { return Num(pts[i].sensors.goal_detector, 3); });
      data += ",\"bp\":" +
              Array(n, [&](std::size_t i) { return Num(pts[i].sensors.ball_position, 3); });
      data +=
          ",\"l\":" + Array(n, [&](std::size_t i) { return std::to_string(pts[i].command.left); });
      data +=
          ",\"r\":" + Array(n, [&](std::size_t i) { return std::to_string(pts[i].command.right); });
      data += ",\"ir\":" + Array(n * world::kNumIr, [&](std::size_t i) {
                return Num(pts[i / world::kNumIr].ir[i % world::kNumIr], 3);
              });
      data += ",\"c\":" + Array(n, [&](std::size_t i) {
                const world::Contacts& c = pts[i].contacts;
                return std::to_string((c.robot_wall ? 1 : 0) | (c.robot_ball ? 2 : 0) |
                                      (c.ball_wall ? 4 : 0) | (c.ball_in_goal ? 8 : 0));
              });
      data +=
          ",\"prim\":" + Array(n, [&](std::size_t i) { return std::to_string(pts[i].primitive); });
      data += ",\"fit\":" + Array(n, [&](std::size_t i) { return Num(pts[i].fitness, 3); });
      std::vector<world::CameraView> views(n);
      for (std::size_t i = 0; i < n; ++i)
        views[i] = world::ComputeView(world, pts[i].robot, &pts[i].ball);
      data += ",\"gb\":" + Array(n, [&](std::size_t i) {
                return std::string(world::ImageClassPartsOf(views[i].image_class).ball !=
                                           world::EdgeState::kNone
                                       ? "1"
                                       : "0");
              });
      data += ",\"gg\":" + Array(n, [&](std::size_t i) {
                return std::string(world::ImageClassPartsOf(views[i].image_class).goal !=
                                           world::EdgeState::kNone
                                       ? "1"
                                       : "0");
              });
      data += ",\"gp\":" + Array(n, [&](std::size_t i) { return Num(views[i].ball_position, 3); });
      data += ",\"cls\":" +
              Array(n, [&](std::size_t i) { return std::to_string(views[i].image_class); });
      data += ",\"cam\":\"" + (tk.frame_pixels ? Base64(tk.frames[r]) : std::string()) + "\"}";
    }
    data += "]}";
  }
  data += "]}";
  std::string out(kViewerStyle);
  out += "<div id=\"evoball-replay\"></div>\n";
  out += "<script type=\"application/json\" id=\"evoball-replay-data\">";
  out += data;
  out += "</script>\n";
  out += kViewerScript;
  return out;
}

std::string HtmlPage(std::string_view title, std::string_view body) {
  std::string out =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<meta name=\"generator\" content=\"evoball\">\n<title>";
  out += HtmlEscape(title);
  out +=
      "</title>\n<style>\nbody{font:14px/1.4 system-ui,-apple-system,Segoe UI,Helvetica,Arial,"
      "sans-serif;margin:12px 18px;color:#111;background:#f6f6f4}\nh1{font-size:20px;margin:4px 0 "
      "8px 0}\nh2{font-size:17px;margin:18px 0 6px "
      "0}\ntable.evt{border-collapse:collapse;font-size:"
      "12px;background:#fff}\ntable.evt th,table.evt td{border:1px solid #ccc;padding:2px 6px;"
      "text-align:right}\ntable.evt th{background:#eee}\ntable.evt td.s{text-align:left}\n"
      "code{font-size:12px}\npre{white-space:pre-wrap}\n</style>\n</head>\n<body>\n";
  out += body;
  out += "</body>\n</html>\n";
  return out;
}

std::string FormatReplayPage(const std::vector<ReplayTrack>& tracks,
                             const world::WorldParams& world, const ReplayOptions& options) {
  std::string body = "<h1>" + HtmlEscape(options.title) + "</h1>\n";
  body += "<div class=\"evr-meta\">";
  for (std::size_t i = 0; i < tracks.size(); ++i)
    body += (i ? " &middot; " : "") + HtmlEscape(tracks[i].trajectory.name);
  body += "</div>\n";
  body += ReplayViewerHtml(tracks, world, options);
  return HtmlPage(options.title, body);
}

}  // namespace evoball::report
