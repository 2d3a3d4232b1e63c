// The Control, Settings and Statistics panels (the gains panel: gains.ts). They only send messages.
import type { Connection } from "./connection";
import { el, num, row } from "./dom";
import { fixed } from "./format";
import { KEYS, PAD_BUTTONS, invert, saveInvert } from "./input";
import { readNumberInput } from "./numberinput";
import type { ControlState, RecordingStatus, Settings, SettingsField, WindType } from "./protocol";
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
      const r = readNumberInput(f, input.value);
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
