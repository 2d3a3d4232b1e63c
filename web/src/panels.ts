// The four panels: Control, Settings, PID tuning, Statistics. They only send messages.
import type { Connection } from "./connection";
import { el, num, row } from "./dom";
import { fixed } from "./format";
import { KEYS, PAD_BUTTONS, invert, saveInvert } from "./input";
import { logSlider } from "./logslider";
import type { ControllerInfo, ControlState, Gains, RecordingStatus, Settings, SettingsField, WindType } from "./protocol";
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
      [sx.value, sy.value, sz.value] = c.setpoint_position_m.map((v) => fixed(v, 2));
    }
  };
}

type SettingsSend = Omit<Settings, "wind">;

/** Element ids the page has always used (tests and bookmarks rely on them); others are set-<name>. */
const SETTINGS_IDS: Record<string, string> = {
  rotors: "set-rotors", tilt_deg: "set-tilt", arm_length_m: "set-arm", center_mass_kg: "set-mc",
  arm_mass_kg: "set-ma", payload_kg: "set-payload", fidelity: "set-fidelity",
};

/** The value typed in a Settings input, or why it cannot be sent (named by its config path). */
export function readSettingsInput(f: SettingsField, text: string): { value: number | null } | { error: string } {
  const t = text.trim();
  if (t === "") return { error: `${f.path}: empty; enter ${f.kind === "int" ? "an integer" : "a number"}` };
  const v = Number(t);
  if (!Number.isFinite(v)) return { error: `${f.path} = ${t}: not a finite number` };
  if (f.kind === "int" && !Number.isInteger(v)) return { error: `${f.path} = ${t}: not an integer` };
  const low = f.min !== null && (f.min_inclusive ? v < f.min : v <= f.min);
  const high = f.max !== null && (f.max_inclusive ? v > f.max : v >= f.max);
  if (low || high) {
    const lo = f.min === null ? "" : `${f.min} ${f.min_inclusive ? "≤" : "<"} `;
    const hi = f.max === null ? "" : ` ${f.max_inclusive ? "≤" : "<"} ${f.max}`;
    return { error: `${f.path} = ${t}: allowed ${lo}${f.name}${hi}` };
  }
  return { value: v };
}

// Inputs, ranges and units come from Hello.settings_fields (the engine's config schema); the page
// refuses what the schema refuses (empty, non-integer, out of range) and the server checks again.
export function settingsPanel(conn: Connection, onError: (field: string, message: string) => void):
  (s: Settings, windTypes: WindType[], fields: SettingsField[]) => void {
  const b = body("panel-settings");
  const form = el("div", { id: "settings-fields" });
  const wind = new WindEditor(b);
  const apply = el("button", { id: "apply" }, "Apply (rebuild vehicle)");
  b.prepend(form);
  b.append(apply);
  let shown: SettingsField[] = [];
  const inputs = new Map<string, HTMLInputElement | HTMLSelectElement>();
  apply.addEventListener("click", () => {
    const out: Record<string, number | string | null> = {};
    for (const f of shown) {
      const input = inputs.get(f.name);
      if (!input) continue;
      if (f.kind === "enum") { out[f.name] = input.value; continue; }
      const r = readSettingsInput(f, input.value);
      if ("error" in r) { onError(f.path, r.error); input.focus(); return; }
      out[f.name] = r.value;
    }
    conn.send({ type: "apply", settings: { ...(out as unknown as SettingsSend), wind: wind.value() } });
  });
  return (s, windTypes, fields) => {
    if (fields.map((f) => f.name + f.kind).join() !== shown.map((f) => f.name + f.kind).join()) {
      shown = fields;
      inputs.clear();
      form.replaceChildren();
      for (const f of fields) {
        const title = `${f.doc} [${f.unit}]`;
        const input = f.kind === "enum"
          ? el("select", { title }, ...f.values.map((v) => el("option", { value: v }, v)))
          : num(`set-${f.name}`, 0, f.kind === "int" ? "1" : "any", f.min ?? undefined, f.max ?? undefined);
        input.id = SETTINGS_IDS[f.name] ?? `set-${f.name}`;
        input.title = title;
        inputs.set(f.name, input);
        form.append(row(`${f.name.replace(/_(m|kg|deg)$/, "").replace(/_/g, " ")}${f.unit === "–" ? "" : ` ${f.unit}`}`, input));
      }
    }
    for (const f of shown) {
      const input = inputs.get(f.name);
      const v = (s as unknown as Record<string, number | string | null>)[f.name];
      if (input) input.value = v === null || v === undefined ? "" : String(v);
    }
    wind.set(s.wind, windTypes);
  };
}

// The controller list comes from Hello.controllers (the engine's schema): every controller with
// gains is offered; its gains are ControlState[gains key].
export function pidPanel(conn: Connection, controllers: () => ControllerInfo[]): (c: ControlState) => void {
  const b = body("panel-pid");
  const pick = el("select", { id: "pid-controller" });
  pick.addEventListener("change", () => conn.send({ type: "controller", controller: pick.value as "pid" | "se3" }));
  const gains = el("div", { id: "pid-gains" });
  b.append(row("controller", pick), gains);
  let offered = "";
  let builtFor = "";
  const inputs = new Map<string, [ReturnType<typeof logSlider>, HTMLInputElement]>();
  return (c) => {
    const list = controllers();
    const flyable = list.filter((x) => x.gains !== null);
    if (flyable.map((x) => x.name).join() !== offered) {
      offered = flyable.map((x) => x.name).join();
      pick.replaceChildren(...flyable.map((x) => el("option", { value: x.name, title: x.doc }, x.name)));
    }
    pick.value = c.controller;
    const own = list.find((x) => x.name === c.controller)?.gains;
    const ctl = (own ?? flyable[0]?.gains ?? "thesis_pid") as "pid" | "thesis_pid" | "se3";
    const loops = c[ctl];
    const key = ctl + Object.keys(loops).join();
    if (key !== builtFor) {
      builtFor = key;
      gains.replaceChildren(el("p", { class: "note", id: "pid-shown" },
        own ? `${c.controller} gains (applied live)` : `${c.controller}: no controller flies; ${ctl} gains shown`));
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
