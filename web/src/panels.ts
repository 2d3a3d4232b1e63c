// The four panels: Control, Settings, PID tuning, Statistics. They only send messages.
import type { Connection } from "./connection";
import { el, num, row } from "./dom";
import { KEYS, PAD_BUTTONS, invert, saveInvert } from "./input";
import { logSlider } from "./logslider";
import type { ControlState, Gains, RecordingStatus, Settings, WindType } from "./protocol";
import { ReplayPanel } from "./replay";
import type { CameraMode } from "./scene";
import { WindEditor } from "./wind";

const body = (id: string) => document.querySelector(`#${id} .body`) as HTMLElement;

export function controlPanel(conn: Connection, onCamera: (m: CameraMode) => void): (c: ControlState) => void {
  const b = body("panel-control");
  const toggles = (["keep_attitude", "keep_altitude", "keep_position"] as const).map((k) => {
    const box = el("input", { id: k, type: "checkbox" });
    box.addEventListener("change", () => conn.send({ type: "modes", [k]: box.checked }));
    b.append(row(k.replace("_", " "), box));
    return [k, box] as const;
  });
  const sx = num("sp-x", 0), sy = num("sp-y", 0), sz = num("sp-z", 15);
  const go = el("button", { id: "sp-go" }, "Go to set-point");
  go.addEventListener("click", () => conn.send({ type: "setpoint", position_m: [+sx.value, +sy.value, +sz.value] }));
  b.append(row("set-point x m", sx), row("set-point y m", sy), row("altitude m", sz), go);
  const btn = (id: string, text: string, f: () => void) => { const x = el("button", { id }, text); x.addEventListener("click", f); return x; };
  b.append(el("div", { class: "buttons" },
    btn("pause", "Pause", () => conn.send({ type: "sim", action: "pause" })),
    btn("resume", "Resume", () => conn.send({ type: "sim", action: "resume" })),
    btn("step", "Step", () => conn.send({ type: "sim", action: "step" })),
    btn("reset", "Reset", () => conn.send({ type: "sim", action: "reset" }))));
  const scale = el("select", { id: "time-scale" });
  for (const v of [0.1, 0.25, 0.5, 1, 2, 5, 10]) scale.append(el("option", { value: String(v) }, `${v}×`));
  scale.value = "1";
  scale.addEventListener("change", () => conn.send({ type: "time_scale", value: +scale.value }));
  const cam = el("select", { id: "camera" });
  for (const v of ["pursuit", "orbit", "onboard"]) cam.append(el("option", { value: v }, v));
  cam.addEventListener("change", () => onCamera(cam.value as CameraMode));
  b.append(row("time scale", scale), row("camera", cam));
  b.append(el("table", { class: "keys" }, ...KEYS.map(([k, d]) => el("tr", {}, el("td", {}, el("kbd", {}, k)), el("td", {}, d)))),
    el("p", { class: "note" }, "Gamepad: left stick yaw/up-down, right stick roll/pitch; " +
      PAD_BUTTONS.map(([, , d]) => d).join(", ") + "."),
    el("p", { class: "note", id: "pad-status" }, "no gamepad"));
  const inv = el("div", { class: "buttons" }, "invert pad:");
  for (const k of ["fwd", "left", "up", "yaw"] as const) {
    const box = el("input", { id: `pad-invert-${k}`, type: "checkbox" });
    box.checked = invert[k];
    box.addEventListener("change", () => { invert[k] = box.checked; saveInvert(); });
    inv.append(el("label", {}, box, k));
  }
  b.append(inv);
  return (c) => {
    for (const [k, box] of toggles) box.checked = c[k];
    if (document.activeElement?.id?.startsWith("sp-") !== true) {
      [sx.value, sy.value, sz.value] = c.setpoint_position_m.map((v) => v.toFixed(2));
    }
  };
}

export function settingsPanel(conn: Connection): (s: Settings, windTypes: WindType[]) => void {
  const b = body("panel-settings");
  const f = {
    rotors: num("set-rotors", 4, "1", 3, 12), tilt_deg: num("set-tilt", 0, "any", -60, 60),
    arm_length_m: num("set-arm", 0.15), center_mass_kg: num("set-mc", 0.2), arm_mass_kg: num("set-ma", 0.125),
    payload_kg: num("set-payload", 0),
  };
  const fid = el("select", { id: "set-fidelity" }, el("option", { value: "thesis" }, "thesis"), el("option", { value: "physical" }, "physical"));
  b.append(row("rotors", f.rotors), row("tilt deg", f.tilt_deg), row("arm length m", f.arm_length_m),
    row("centre mass kg", f.center_mass_kg), row("arm mass kg", f.arm_mass_kg), row("payload kg", f.payload_kg),
    row("fidelity", fid));
  const wind = new WindEditor(b);
  const apply = el("button", { id: "apply" }, "Apply (rebuild vehicle)");
  apply.addEventListener("click", () => conn.send({ type: "apply", settings: {
    rotors: Math.round(+f.rotors.value), tilt_deg: +f.tilt_deg.value, arm_length_m: +f.arm_length_m.value,
    center_mass_kg: +f.center_mass_kg.value, arm_mass_kg: +f.arm_mass_kg.value, payload_kg: +f.payload_kg.value,
    fidelity: fid.value as Settings["fidelity"], wind: wind.value() } }));
  b.append(apply);
  return (s, windTypes) => {
    for (const k of Object.keys(f) as (keyof typeof f)[]) f[k].value = String(s[k]);
    fid.value = s.fidelity;
    wind.set(s.wind, windTypes);
  };
}

export function pidPanel(conn: Connection): (c: ControlState) => void {
  const b = body("panel-pid");
  const pick = el("select", { id: "pid-controller" },
    el("option", { value: "thesis-pid", title: "thesis Algorithm 2, frame-based" }, "thesis-pid"),
    el("option", { value: "pid", title: "cascaded position → attitude → rate, dt-aware" }, "pid (cascaded)"));
  pick.addEventListener("change", () => conn.send({ type: "controller", controller: pick.value as "pid" }));
  const gains = el("div", { id: "pid-gains" });
  b.append(row("controller", pick), gains);
  let builtFor = "";
  const inputs = new Map<string, [ReturnType<typeof logSlider>, HTMLInputElement]>();
  return (c) => {
    pick.value = c.controller;
    const ctl = c.controller === "pid" ? "pid" : "thesis_pid";
    const loops = c[ctl];
    const key = ctl + Object.keys(loops).join();
    if (key !== builtFor) {
      builtFor = key;
      gains.replaceChildren(el("p", { class: "note", id: "pid-shown" },
        c.controller === "open-loop" ? "open-loop: no controller flies; thesis-pid gains shown" : `${c.controller} gains (applied live)`));
      inputs.clear();
      for (const [loop, g] of Object.entries(loops)) {
        gains.append(el("h4", {}, loop));
        for (const k of ["kp", "ki", "kd"] as const) {
          const v = g[k];
          const box = num(`pidn-${loop}-${k}`, v, "any", 0);
          const send = (x: number) => conn.send({ type: "gains", controller: ctl, loop: loop as "position", [k]: x });
          // A log scale over 0.01×–100× of the gain the session started with (a zero gain: of 1).
          const slider = logSlider(`pid-${loop}-${k}`, v > 0 ? v : 1, v, (x) => { box.value = String(x); send(x); });
          box.addEventListener("change", () => { slider.set(+box.value); send(+box.value); });
          gains.append(row(k, slider.input, box));
          inputs.set(`${loop}.${k}`, [slider, box]);
        }
      }
    }
    for (const [loop, g] of Object.entries(loops) as [string, Gains][]) {
      for (const k of ["kp", "ki", "kd"] as const) {
        const pair = inputs.get(`${loop}.${k}`);
        if (pair && document.activeElement !== pair[0].input && document.activeElement !== pair[1]) {
          pair[1].value = String(g[k]);
          pair[0].set(g[k]);
        }
      }
    }
  };
}

export function statsPanel(conn: Connection, session: () => string | null, onError: (field: string, message: string) => void):
  { live: HTMLElement; recording: (r: RecordingStatus) => void; replay: ReplayPanel } {
  const b = body("panel-stats");
  const live = el("div", { id: "live" });
  const start = el("button", { id: "rec-start" }, "Record");
  const stop = el("button", { id: "rec-stop" }, "Stop");
  start.addEventListener("click", () => conn.send({ type: "record", action: "start" }));
  stop.addEventListener("click", () => conn.send({ type: "record", action: "stop" }));
  const csv = el("a", { id: "dl-csv", download: "gustlab-recording.csv" }, "CSV");
  const pq = el("a", { id: "dl-parquet", download: "gustlab-recording.parquet" }, "Parquet");
  const status = el("span", { id: "rec-status" }, "not recording");
  b.append(live, el("div", { class: "buttons" }, start, stop, status), el("div", {}, "download: ", csv, " · ", pq));
  const replay = new ReplayPanel(b, conn, session, onError);
  return {
    live, replay,
    recording: (r) => {
      status.textContent = r.active ? "recording…" : `${r.rows} rows recorded`;
      csv.href = r.csv_url;
      pq.href = r.parquet_url;
    },
  };
}
