// The gains panel: the active controller's gains table, applied live. Everything it shows comes
// from Hello (the engine's config schema): the controllers with gains (Hello.controllers) and the
// fields of each one's table (Hello.gain_fields): a section of kp, ki, kd per PID table, a row per
// number, each value a log slider and a number box. No controller or loop names here.
import type { Connection } from "./connection";
import { el, num, row } from "./dom";
import { logSlider } from "./logslider";
import { readNumberInput } from "./numberinput";
import type { ControllerInfo, ControlState, GainField, Gains, Hello } from "./protocol";

type GainsKey = NonNullable<ControllerInfo["gains"]>;
type Report = (field: string, message: string) => void;

/** One value of the panel: its slider and number box, and how the server's value is shown. */
interface ValueInput { show: (v: number) => void }

/** A PID table's term by name (undefined: not in it). */
const termOf = (g: Gains, name: string): number | undefined => new Map(Object.entries(g)).get(name);

/** ``v`` within the field's inclusive bounds (a log slider's far ends can pass them). */
function clamp(f: GainField, v: number): number {
  if (f.max !== null && f.max_inclusive && v > f.max) return f.max;
  if (f.min !== null && f.min_inclusive && v < f.min) return f.min;
  return v;
}

/** A log slider (0.01×–100× of the starting value; a zero value: of 1) and a number box for the
 * number ``f`` (a gains field or a PID term), ids ``pid-<id>`` / ``pidn-<id>``. */
function valueInput(parent: HTMLElement, label: string, id: string, f: GainField, start: number,
  send: (v: number) => void, report: Report): ValueInput {
  let last = start;
  const box = num(`pidn-${id}`, start, "any", f.min ?? undefined, f.max ?? undefined);
  const slider = logSlider(`pid-${id}`, start > 0 ? start : 1, start, (x) => {
    last = clamp(f, x);
    box.value = String(last);
    send(last);
  });
  box.addEventListener("change", () => {
    const r = readNumberInput(f, box.value);
    if ("error" in r) { report(f.path, r.error); box.value = String(last); return; }
    last = r.value;
    slider.set(last);
    send(last);
  });
  const title = `${f.doc} [${f.unit}]`;
  slider.input.title = `${title}; ${slider.input.title}`;
  box.title = title;
  parent.append(row(label, slider.input, box));
  return {
    show: (v) => {
      last = v;
      if (document.activeElement === slider.input || document.activeElement === box) return;
      box.value = String(v);
      slider.set(v);
    },
  };
}

/** The inputs of one controller's table; returns how to show the server's values. */
function buildTable(parent: HTMLElement, conn: Connection, key: GainsKey, fields: GainField[],
  values: Record<string, Gains | number>, report: Report): (values: Record<string, Gains | number>) => void {
  const shows: ((values: Record<string, Gains | number>) => void)[] = [];
  for (const f of fields) {
    const v = values[f.name];
    if (f.kind === "pid") {
      parent.append(el("h4", { title: `${f.doc} [${f.unit}]` }, f.name));
      for (const t of f.terms) {
        const start = typeof v === "object" ? termOf(v, t.name) ?? 0 : 0;
        const input = valueInput(parent, t.name, `${f.name}-${t.name}`, t, start,
          (x) => conn.send({ type: "gains", controller: key, loop: f.name, [t.name]: x }), report);
        shows.push((now) => { const g = now[f.name]; if (typeof g === "object") input.show(termOf(g, t.name) ?? 0); });
      }
    } else {
      const label = f.unit === "–" ? f.name : `${f.name} ${f.unit}`;
      const input = valueInput(parent, label, f.name, f, typeof v === "number" ? v : 0,
        (x) => conn.send({ type: "gain", controller: key, field: f.name, value: x }), report);
      shows.push((now) => { const x = now[f.name]; if (typeof x === "number") input.show(x); });
    }
  }
  return (now) => { for (const s of shows) s(now); };
}

export function gainsPanel(conn: Connection, hello: () => Hello | null, report: Report): (c: ControlState) => void {
  const b = document.querySelector("#panel-pid .body") as HTMLElement;
  const pick = el("select", { id: "pid-controller" });
  pick.addEventListener("change", () => {
    const info = hello()?.controllers.find((x) => x.name === pick.value);
    if (info) conn.send({ type: "controller", controller: info.name });
  });
  const table = el("div", { id: "pid-gains" });
  b.append(row("controller", pick), table);
  let offered = "";
  let builtFor = "";
  let show: (values: Record<string, Gains | number>) => void = () => {};
  return (c) => {
    const h = hello();
    if (!h) return;
    const flyable = h.controllers.filter((x) => x.gains !== null);
    if (flyable.map((x) => x.name).join() !== offered) {
      offered = flyable.map((x) => x.name).join();
      pick.replaceChildren(...flyable.map((x) => el("option", { value: x.name, title: x.doc }, x.name)));
    }
    pick.value = c.controller;
    const own = h.controllers.find((x) => x.name === c.controller)?.gains ?? null;
    const key = own ?? flyable[0]?.gains ?? null;
    if (key === null) { table.replaceChildren(); builtFor = ""; return; }
    const fields = h.gain_fields[key] ?? [];
    const values = c.gains[key] ?? {};
    const signature = key + ":" + fields.map((f) => f.name + f.kind).join();
    if (signature !== builtFor) {
      builtFor = signature;
      table.replaceChildren(el("p", { class: "note", id: "pid-shown" },
        own ? `${c.controller} gains (applied live)` : `${c.controller}: no controller flies; ${key} gains shown`));
      show = buildTable(table, conn, key, fields, values, report);
    }
    show(values);
  };
}
