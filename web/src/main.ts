// The page: one session, the 3D view, the HUD and the panels. No physics here: the page
// draws the streamed State and sends inputs.
import "./style.css";
import { Connection } from "./connection";
import { readAxes } from "./input";
import { controlPanel, pidPanel, settingsPanel, statsPanel } from "./panels";
import { Plots } from "./plots";
import type { ControlState, Hello, ReplayStatus, State } from "./protocol";
import { type CameraMode, View, eulerDeg } from "./scene";

const view = new View(document.getElementById("view")!);
const conn = new Connection(`${location.protocol === "https:" ? "wss" : "ws"}://${location.host}/ws`);
const hud = document.getElementById("hud")!;
const errorBox = document.getElementById("error")!;
const CAMERAS: CameraMode[] = ["pursuit", "orbit", "onboard"];

const app = {
  conn, view,
  hello: null as Hello | null,
  state: null as State | null,
  control: null as ControlState | null,
  replay: null as ReplayStatus | null,
  fps: 0,
  latencyMs: [] as number[],
  errors: [] as string[],
  states: 0,
};
(window as unknown as { gustlab: typeof app }).gustlab = app;

const setCamera = (m: CameraMode) => { view.cameraMode = m; (document.getElementById("camera") as HTMLSelectElement).value = m; };
const showControl = controlPanel(conn, setCamera);
const showSettings = settingsPanel(conn, (f, m) => showError(f, m));
const showPid = pidPanel(conn, () => app.hello?.controllers ?? []);
const stats = statsPanel(conn, () => app.hello?.session ?? null, (f, m) => showError(f, m));
const plots = new Plots(stats.plots);

let errorTimer = 0;
function showError(field: string, message: string): void {
  app.errors.push(`${field}: ${message}`);
  errorBox.textContent = `Rejected — ${field}: ${message}`;
  errorBox.hidden = false;
  clearTimeout(errorTimer);
  errorTimer = window.setTimeout(() => (errorBox.hidden = true), 8000);
}
errorBox.addEventListener("click", () => (errorBox.hidden = true));

let setpoint: [number, number, number] = [0, 0, 15];
let seq = 0;
const pending = new Map<number, number>(); // seq → send time (ms)

conn.on((m) => {
  switch (m.type) {
    case "hello":
      app.hello = m;
      if (!app.replay?.active) view.build(m.model);
      showSettings(m.settings, m.wind_types, m.settings_fields);
      setControl(m.control);
      plots.clear();
      break;
    case "state": {
      const prev = app.state;
      app.state = m;
      app.states++;
      if (prev && m.t_s < prev.t_s) view.clearTrail();
      for (const [s, t] of pending) {
        if (m.input_seq >= s) { app.latencyMs.push(performance.now() - t); pending.delete(s); }
      }
      plots.push(m);
      stats.replay.tick(m);
      break;
    }
    case "control": setControl(m.control); break;
    case "error": showError(m.field, m.message); break;
    case "recording": stats.recording(m); break;
    case "replay_status": showReplay(m); break;
    case "pong": break;
  }
});

// A replay draws the file's vehicle (or the current one); leaving it redraws the live vehicle.
function showReplay(r: ReplayStatus): void {
  const prev = app.replay;
  app.replay = r;
  const key = (s: ReplayStatus | null) => (s?.active ? `${s.source}|${s.rows}|${s.run_index}|${s.t_start_s}` : "");
  if (key(r) !== key(prev)) {
    if (r.active && r.model) view.build(r.model);
    else if (app.hello) view.build(app.hello.model);
    view.clearTrail();
    plots.clear();
  }
  stats.replay.show(r);
}

function setControl(c: ControlState): void {
  app.control = c;
  setpoint = [...c.setpoint_position_m];
  showControl(c);
  showPid(c);
}

window.addEventListener("keydown", (e) => {
  if ((e.target as HTMLElement)?.tagName === "INPUT") return;
  if (e.key === " ") {
    if (app.replay?.active) conn.send({ type: "replay", action: app.state?.paused ? "play" : "pause" });
    else conn.send({ type: "sim", action: app.state?.paused ? "resume" : "pause" });
    e.preventDefault();
  }
  if (e.key === "Backspace") conn.send({ type: "sim", action: "reset" });
  if (e.key.toLowerCase() === "c") setCamera(CAMERAS[(CAMERAS.indexOf(view.cameraMode) + 1) % CAMERAS.length]);
});

// Inputs: keys/gamepad → set-point (keep position) or sticks, sent at most 30 times a second.
let lastSent = 0, lastSticks = "", lastSetpointSent = 0;
function sendInputs(dt: number): void {
  const c = app.control;
  if (!c || !conn.open || app.replay?.active) return; // the live simulation waits during a replay
  const a = readAxes();
  const now = performance.now();
  if (c.keep_position && (a.fwd || a.left || (c.keep_altitude && a.up))) {
    setpoint = [setpoint[0] + 3 * a.fwd * dt, setpoint[1] + 3 * a.left * dt,
      Math.max(0, setpoint[2] + (c.keep_altitude ? 2 * a.up * dt : 0))];
    if (now - lastSetpointSent > 50) { lastSetpointSent = now; conn.send({ type: "setpoint", position_m: setpoint, yaw_deg: c.setpoint_yaw_deg }); }
  }
  const sticks = {
    thrust: c.keep_altitude ? 0 : Math.max(0, Math.min(1, 0.55 + 0.45 * a.up)),
    pitch: c.keep_position ? 0 : 0.5 * a.fwd,
    roll: c.keep_position ? 0 : -0.5 * a.left,
    yaw_rate: a.yaw,
  };
  const key = JSON.stringify(sticks);
  if (key !== lastSticks || now - lastSent > 250) {
    if (key === lastSticks && now - lastSent < 250) return;
    lastSticks = key; lastSent = now;
    seq++;
    pending.set(seq, now);
    if (pending.size > 50) pending.delete(pending.keys().next().value as number);
    conn.send({ type: "manual", ...sticks, seq });
  }
}

function updateHud(s: State, fps: number): void {
  const [r, p, y] = eulerDeg(s.q_WB_wxyz);
  const wind = Math.hypot(s.wind_v_W[0], s.wind_v_W[1]);
  const wdir = (Math.atan2(s.wind_v_W[1], s.wind_v_W[0]) * 180) / Math.PI;
  const lat = app.latencyMs.length ? app.latencyMs[app.latencyMs.length - 1].toFixed(0) + " ms" : "–";
  hud.innerHTML =
    (s.replay ? `<b id="hud-replay">REPLAY</b> ${app.replay?.source ?? ""}<br>` : "") +
    `<b>t</b> ${s.t_s.toFixed(2)} s ${s.paused ? "<b>PAUSED</b>" : ""} ×${s.time_scale} · ${s.status}<br>` +
    `<b>altitude</b> <span id="hud-alt">${s.p_W[2].toFixed(2)}</span> m · <b>speed</b> ${Math.hypot(...s.v_W).toFixed(2)} m/s<br>` +
    `<b>attitude</b> roll ${r.toFixed(1)}° pitch ${p.toFixed(1)}° yaw ${y.toFixed(1)}°<br>` +
    `<b>wind</b> ${wind.toFixed(2)} m/s toward ${wdir.toFixed(0)}° · vertical ${s.wind_v_W[2].toFixed(2)}<br>` +
    `<b>thrust</b> ${s.rotor_thrust_n.map((t) => t.toFixed(2)).join(" ")} N<br>` +
    `<span class="small">grid 1 m (bold 10 m) · ${fps.toFixed(0)} fps · input ${lat}</span>`;
  stats.live.textContent =
    `δ_att ${s.delta_att_rad_s.toFixed(3)} rad/s · δ_alt ${s.delta_alt_m.toFixed(3)} m · δ_pos ${s.delta_pos_m.toFixed(3)} m`;
}

let last = performance.now(), frames = 0, fpsT = last, hudT = 0;
function frame(now: number): void {
  const dt = Math.min(0.1, (now - last) / 1000);
  last = now;
  frames++;
  if (now - fpsT > 1000) { app.fps = (frames * 1000) / (now - fpsT); frames = 0; fpsT = now; }
  sendInputs(dt);
  if (app.state) {
    view.update(app.state, setpoint, dt);
    // The HUD is text: 10 Hz is plenty and keeps DOM layout out of most frames.
    if (now - hudT > 100) { hudT = now; updateHud(app.state, app.fps); }
  }
  view.render();
  requestAnimationFrame(frame);
}
requestAnimationFrame(frame);
