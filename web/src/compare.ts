// The Compare panel: pick 2–6 designs (the current vehicle with other rotor counts, tilts, arm
// lengths, payloads or controllers), fly them together in one wind realisation, drawn side by
// side or as ghosts; a live table of each one's δ statistics.
import { fixed } from "./format";
import type { Connection } from "./connection";
import { el, row } from "./dom";
import { VEHICLE_COLOURS } from "./plots";
import type { CompareState, CompareStatus, Design } from "./protocol";

export const PRESET_DESIGNS: Design[] = [
  { name: "quad", rotors: 4 }, { name: "hexa", rotors: 6 }, { name: "octo", rotors: 8 }, { name: "tri", rotors: 3 },
];

export function comparePanel(conn: Connection, onError: (f: string, m: string) => void):
  { show: (c: CompareStatus | null) => void; table: (m: CompareState) => void } {
  const b = document.querySelector("#panel-compare .body") as HTMLElement;
  const text = el("textarea", { id: "compare-designs", rows: "5", spellcheck: "false" });
  text.value = PRESET_DESIGNS.map((d) => JSON.stringify(d)).join("\n");
  const ghosts = el("input", { id: "compare-ghosts", type: "checkbox" });
  const start = el("button", { id: "compare-start" }, "Compare");
  const stop = el("button", { id: "compare-stop" }, "Stop comparing");
  const status = el("p", { class: "note", id: "compare-status" }, "one design per line (JSON): name, and any of rotors, tilt_deg, arm_length_m, payload_kg, controller");
  const tbody = el("tbody");
  const table = el("table", { class: "compare", id: "compare-table" },
    el("thead", {}, el("tr", {}, ...["design", "δ_att rms", "δ_alt rms", "δ_pos rms", "δ_pos max", "status"].map((h) => el("th", {}, h)))), tbody);
  start.addEventListener("click", () => {
    let designs: Design[];
    try {
      designs = text.value.split("\n").map((l) => l.trim()).filter(Boolean).map((l) => JSON.parse(l) as Design);
    } catch (e) { onError("designs", `each line must be a JSON object: ${e}`); return; }
    conn.send({ type: "compare", designs, ghosts: ghosts.checked });
  });
  stop.addEventListener("click", () => conn.send({ type: "compare_stop" }));
  b.append(text, row("ghosts (one set-point)", ghosts), el("div", { class: "buttons" }, start, stop), status, table);
  let names: string[] = [];
  return {
    show: (c) => {
      names = c ? c.designs.map((d) => d.name) : [];
      tbody.replaceChildren();
      status.textContent = c ? `comparing ${c.designs.length} designs in one wind (seed ${c.seed}, run ${c.run_index})` : "not comparing";
    },
    table: (m) => {
      if (tbody.rows.length !== m.stats.length) {
        tbody.replaceChildren(...m.stats.map((_, i) => el("tr", {},
          el("td", {}, swatch(VEHICLE_COLOURS[i % VEHICLE_COLOURS.length]), names[i] ?? `#${i + 1}`),
          el("td"), el("td"), el("td"), el("td"), el("td"))));
      }
      m.stats.forEach((s, i) => {
        const cells = tbody.rows[i].cells;
        const v = [fixed(s.delta_att_rms_rad_s, 3), fixed(s.delta_alt_rms_m, 3), fixed(s.delta_pos_rms_m, 3), fixed(s.delta_pos_max_m, 3), s.status];
        v.forEach((t, j) => { if (cells[j + 1].textContent !== t) cells[j + 1].textContent = t; });
      });
    },
  };
}

/** A colour square (set through the CSSOM: a style attribute would need 'unsafe-inline' under a CSP). */
function swatch(colour: string): HTMLElement {
  const e = el("span", { class: "swatch" });
  e.style.background = colour;
  return e;
}
