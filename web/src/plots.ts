// Time plots of the streamed samples (uPlot), redrawn a few times a second.
import uPlot from "uplot";
import "uplot/dist/uPlot.min.css";
import { plotValue } from "./format";
import type { State } from "./protocol";

const WINDOW_S = 30;
export interface Series { label: string; stroke: string; value: (s: State) => number; }
export const GROUPS: { title: string; series: Series[] }[] = [
  { title: "δ measures", series: [
    { label: "δ_att rad/s", stroke: "#d62728", value: (s) => s.delta_att_rad_s },
    { label: "δ_alt m", stroke: "#2ca02c", value: (s) => s.delta_alt_m },
    { label: "δ_pos m", stroke: "#1f77b4", value: (s) => s.delta_pos_m }] },
  { title: "altitude, speed", series: [
    { label: "altitude m", stroke: "#9467bd", value: (s) => s.p_W[2] },
    { label: "speed m/s", stroke: "#8c564b", value: (s) => Math.hypot(...s.v_W) }] },
  { title: "wind", series: [
    { label: "wind m/s", stroke: "#17becf", value: (s) => Math.hypot(...s.wind_v_W) }] },
];

export class Plots {
  private plots: uPlot[] = [];
  private data: number[][][] = [];
  private last = 0;

  constructor(host: HTMLElement) {
    for (const g of GROUPS) {
      const d: number[][] = [[], ...g.series.map(() => [])];
      this.data.push(d);
      const el = document.createElement("div");
      host.appendChild(el);
      this.plots.push(new uPlot({
        title: g.title, width: 330, height: 140, scales: { x: { time: false } },
        series: [{ label: "t s" }, ...g.series.map((s) => ({ label: s.label, stroke: s.stroke }))],
        legend: { show: true },
      }, d as uPlot.AlignedData, el));
    }
  }

  push(s: State): void {
    if (plotValue(s.t_s) === null) return; // no time, no point
    this.data.forEach((d, i) => {
      if (d[0].length && s.t_s < d[0][d[0].length - 1]) d.forEach((col) => (col.length = 0)); // reset
      d[0].push(s.t_s);
      GROUPS[i].series.forEach((ser, j) => d[j + 1].push(plotValue(ser.value(s)) as number)); // null: a gap
      while (d[0].length && d[0][0] < s.t_s - WINDOW_S) d.forEach((col) => col.shift());
    });
    const now = performance.now();
    if (now - this.last > 200) {
      this.last = now;
      this.plots.forEach((p, i) => p.setData(this.data[i] as uPlot.AlignedData));
    }
  }

  clear(): void { this.data.forEach((d) => d.forEach((c) => (c.length = 0))); }
}
