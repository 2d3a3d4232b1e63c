// Time plots of the streamed samples (uPlot): x, y, z and yaw against their set-points, the δ
// measures (their own scales, ranges automatic) and the wind that acts. Redrawn a few times a
// second; with several vehicles (compare mode) each vehicle is one line per quantity, in its colour.
import uPlot from "uplot";
import "uplot/dist/uPlot.min.css";
import { plotValue } from "./format";
import type { State } from "./protocol";
import { eulerDeg } from "./scene";

const WINDOW_S = 30;
/** What one sample of the page knows: the state and the set-point it flew to. */
export interface Sample { s: State; setpoint: [number, number, number]; yawSetpointDeg: number; }
interface Quantity { label: string; scale?: string; value: (x: Sample) => number; dash?: boolean; }
interface Group { id: string; title: string; quantities: Quantity[]; perVehicle: boolean; }

const windOf = (s: State) => (s.wind_force_W_n ? Math.hypot(...s.wind_force_W_n) : Math.hypot(...s.wind_v_W));
export const GROUPS: Group[] = [
  { id: "plot-xy", title: "x, y vs set-point (m)", perVehicle: false, quantities: [
    { label: "x m", value: (x) => x.s.p_W[0] }, { label: "x set-point", value: (x) => x.setpoint[0], dash: true },
    { label: "y m", value: (x) => x.s.p_W[1] }, { label: "y set-point", value: (x) => x.setpoint[1], dash: true }] },
  { id: "plot-z", title: "altitude z vs set-point (m)", perVehicle: true, quantities: [
    { label: "z m", value: (x) => x.s.p_W[2] }, { label: "z set-point", value: (x) => x.setpoint[2], dash: true }] },
  { id: "plot-yaw", title: "yaw vs set-point (°)", perVehicle: true, quantities: [
    { label: "yaw °", value: (x) => eulerDeg(x.s.q_WB_wxyz)[2] },
    { label: "yaw set-point", value: (x) => x.yawSetpointDeg, dash: true }] },
  { id: "plot-delta", title: "δ measures", perVehicle: true, quantities: [
    { label: "δ_att rad/s", scale: "rad", value: (x) => x.s.delta_att_rad_s },
    { label: "δ_alt m", value: (x) => x.s.delta_alt_m },
    { label: "δ_pos m", value: (x) => x.s.delta_pos_m }] },
  { id: "plot-wind", title: "wind acting (N or m/s)", perVehicle: false, quantities: [
    { label: "wind", value: (x) => windOf(x.s) }] },
];
const COLOURS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#17becf", "#8c564b", "#e377c2"];
export const VEHICLE_COLOURS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#17becf"];

export class Plots {
  private plots: uPlot[] = [];
  private data: number[][][] = [];
  private last = 0;
  private vehicles = 0;
  /** Series labels per plot, in order (tests read them). */
  labels: string[][] = [];

  constructor(private host: HTMLElement, private width = 300, private height = 120) { this.build(1, []); }

  /** One line per quantity (single vehicle) or per vehicle and quantity (compare mode). */
  build(vehicles: number, names: string[]): void {
    this.plots.forEach((p) => p.destroy());
    this.host.replaceChildren();
    this.plots = []; this.data = []; this.labels = [];
    this.vehicles = vehicles;
    for (const g of GROUPS) {
      const series: uPlot.Series[] = [{ label: "t s" }];
      const labels: string[] = [];
      const many = vehicles > 1;
      const vs = many && g.perVehicle ? [...Array(vehicles).keys()] : [0];
      for (const v of vs) {
        g.quantities.forEach((q, j) => {
          const label = many && g.perVehicle ? `${names[v] ?? `#${v + 1}`} ${q.label}` : q.label;
          const stroke = many && g.perVehicle ? VEHICLE_COLOURS[v % VEHICLE_COLOURS.length] : COLOURS[j % COLOURS.length];
          series.push({ label, stroke, scale: q.scale ?? "y", dash: q.dash || (many && j > 0) ? [4, 3] : undefined,
            width: q.dash ? 1 : 1.5 });
          labels.push(label);
        });
      }
      const axes: uPlot.Axis[] = [{}, { scale: "y", size: 40 }];
      if (g.quantities.some((q) => q.scale === "rad")) axes.push({ scale: "rad", side: 1, size: 40, grid: { show: false } });
      const d: number[][] = [[], ...labels.map(() => [])];
      this.data.push(d);
      this.labels.push(labels);
      const el = document.createElement("div");
      el.id = g.id;
      el.className = "plot";
      this.host.appendChild(el);
      this.plots.push(new uPlot({
        title: g.title, width: this.width, height: this.height, scales: { x: { time: false } }, series, axes,
        legend: { show: false }, cursor: { show: false },
      }, d as uPlot.AlignedData, el));
    }
  }

  /** One sample per vehicle (the same time for all). */
  push(samples: Sample[]): void {
    if (!samples.length) return;
    const t = samples[0].s.t_s;
    if (plotValue(t) === null) return; // no time, no point
    if (samples.length !== this.vehicles) return;
    this.data.forEach((d, i) => {
      if (d[0].length && t < d[0][d[0].length - 1]) d.forEach((col) => (col.length = 0)); // time went back: reset
      d[0].push(t);
      const g = GROUPS[i];
      const vs = this.vehicles > 1 && g.perVehicle ? samples : [samples[0]];
      let k = 1;
      for (const x of vs) for (const q of g.quantities) d[k++].push(plotValue(q.value(x)) as number); // null: a gap
      while (d[0].length && d[0][0] < t - WINDOW_S) d.forEach((col) => col.shift());
    });
    const now = performance.now();
    if (now - this.last > 250) {
      this.last = now;
      this.plots.forEach((p, i) => p.setData(this.data[i] as uPlot.AlignedData));
    }
  }

  /** The last plotted value of each series of plot `id` (tests compare it with the state). */
  lastValues(id: string): number[] {
    const i = GROUPS.findIndex((g) => g.id === id);
    return this.data[i].slice(1).map((c) => c[c.length - 1]);
  }

  resize(width: number, height: number): void {
    this.width = width; this.height = height;
    this.plots.forEach((p) => p.setSize({ width, height }));
  }

  clear(): void { this.data.forEach((d) => d.forEach((c) => (c.length = 0))); }
}
