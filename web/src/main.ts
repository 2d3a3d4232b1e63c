// The page: one session, the 3D view, the HUD and the panels. No physics here: the page
// draws the streamed State and sends inputs.
import "./style.css";
import { Connection } from "./connection";
import { readAxes } from "./input";
import { controlPanel, pidPanel, settingsPanel, statsPanel } from "./panels";
import { el } from "./dom";
import { fixed, norm, within } from "./format";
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

// The HUD is built once from DOM nodes and updated through textContent: file names and every
// other string from the server stay text, never markup.
const hudLines = {
  replay: el("div", { id: "hud-replay-line" }), time: el("div"), alt: el("span", { id: "hud-alt" }),
  speed: el("span"), attitude: el("div"), wind: el("div"), thrust: el("div"), small: el("span", { class: "small" }),
};
hud.replaceChildren(hudLines.replay, hudLines.time,
  el("div", {}, el("b", {}, "altitude"), " ", hudLines.alt, " m · ", el("b", {}, "speed"), " ", hudLines.speed),
  hudLines.attitude, hudLines.wind, hudLines.thrust, hudLines.small);

function labelled(line: HTMLElement, label: string, text: string, flag = ""): void {
  line.replaceChildren(el("b", {}, label), ` ${text}`, ...(flag ? [" ", el("b", {}, flag)] : []));
}

function updateHud(s: State, fps: number): void {
  const [r, p, y] = within(2, s.q_WB_wxyz) ? eulerDeg(s.q_WB_wxyz) : [NaN, NaN, NaN];
  const wv = s.wind_v_W ?? [];
  const wind = norm([wv[0], wv[1]]);
  const wdir = (Math.atan2(wv[1], wv[0]) * 180) / Math.PI;
  const lat = app.latencyMs.length ? fixed(app.latencyMs[app.latencyMs.length - 1], 0) + " ms" : "–";
  hudLines.replay.hidden = !s.replay;
  if (s.replay) hudLines.replay.replaceChildren(el("b", { id: "hud-replay" }, "REPLAY"), ` ${app.replay?.source ?? ""}`);
  labelled(hudLines.time, "t", `${fixed(s.t_s, 2)} s ×${fixed(s.time_scale, 1)} · ${s.status}`, s.paused ? "PAUSED" : "");
  hudLines.alt.textContent = fixed(s.p_W?.[2], 2);
  hudLines.speed.textContent = `${fixed(norm(s.v_W), 2)} m/s`;
  labelled(hudLines.attitude, "attitude", `roll ${fixed(r, 1)}° pitch ${fixed(p, 1)}° yaw ${fixed(y, 1)}°`);
  labelled(hudLines.wind, "wind", `${fixed(wind, 2)} m/s toward ${fixed(wdir, 0)}° · vertical ${fixed(wv[2], 2)}`);
  labelled(hudLines.thrust, "thrust", `${(s.rotor_thrust_n ?? []).map((t) => fixed(t, 2)).join(" ")} N`);
  hudLines.small.textContent = `grid 1 m (bold 10 m) · ${fixed(fps, 0)} fps · input ${lat}`;
  stats.live.textContent =
    `δ_att ${fixed(s.delta_att_rad_s, 3)} rad/s · δ_alt ${fixed(s.delta_alt_m, 3)} m · δ_pos ${fixed(s.delta_pos_m, 3)} m`;
}

let last = performance.now(), frames = 0, fpsT = last, hudT = 0;
function frame(now: number): void {
  const dt = Math.min(0.1, (now - last) / 1000);
  last = now;
  frames++;
  if (now - fpsT > 1000) { app.fps = (frames * 1000) / (now - fpsT); frames = 0; fpsT = now; }
  sendInputs(dt);
  if (app.state) {
    // A state the 3D view cannot draw (non-finite or beyond the world's 1e6 m) keeps the last pose.
    const s = app.state;
    if (within(1e7, s.t_s, s.p_W, s.q_WB_wxyz, s.rotor_speed_rad_s, s.rotor_thrust_n, s.wind_v_W, setpoint)) {
      view.update(s, setpoint, dt);
    }
    // The HUD is text: 10 Hz is plenty and keeps DOM layout out of most frames.
    if (now - hudT > 100) { hudT = now; updateHud(app.state, app.fps); }
  }
  view.render();
  requestAnimationFrame(frame);
}
requestAnimationFrame(frame);
