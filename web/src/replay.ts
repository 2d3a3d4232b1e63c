// Replay controls of the Statistics panel: replay this session's recording, or load a telemetry
// file (`gustlab fly` Parquet/CSV or a downloaded recording) by POST /replay/<session>; then play,
// pause, scrub, change speed, go back to live.
// The server streams the replay as ordinary State messages (State.replay = true).
import type { Connection } from "./connection";
import { el, row } from "./dom";
import { fixed } from "./format";
import type { ReplayStatus, State } from "./protocol";

export class ReplayPanel {
  private status = el("span", { id: "replay-status" }, "no replay loaded");
  private seek = el("input", { id: "replay-seek", type: "range", min: "0", max: "1", step: "0.01", value: "0" });
  private time = el("span", { id: "replay-time" }, "");
  private dragging = false;

  constructor(host: HTMLElement, private conn: Connection, private session: () => string | null,
    private onError: (field: string, message: string) => void) {
    const file = el("input", { id: "replay-file", type: "file", accept: ".parquet,.csv" });
    const run = el("input", { id: "replay-run", type: "number", min: "0", step: "1", placeholder: "first" });
    const load = el("button", { id: "replay-load" }, "Load replay");
    load.addEventListener("click", () => { const f = file.files?.[0]; if (f) void this.upload(f, run.value); else onError("file", "choose a file first"); });
    const btn = (id: string, text: string, action: "play" | "pause" | "stop") => {
      const b = el("button", { id }, text);
      b.addEventListener("click", () => conn.send({ type: "replay", action }));
      return b;
    };
    const speed = el("select", { id: "replay-speed" });
    for (const v of [0.1, 0.25, 0.5, 1, 2, 5, 10]) speed.append(el("option", { value: String(v) }, `${v}×`));
    speed.value = "1";
    speed.addEventListener("change", () => conn.send({ type: "replay_speed", value: +speed.value }));
    this.seek.addEventListener("input", () => { this.dragging = true; conn.send({ type: "replay_seek", t_s: +this.seek.value }); });
    this.seek.addEventListener("change", () => (this.dragging = false));
    const mine = el("button", { id: "replay-recording", title: "replay what Record … Stop captured" }, "Replay recording");
    mine.addEventListener("click", () => conn.send({ type: "replay_recording" }));
    host.append(el("h4", {}, "Replay"), el("div", { class: "buttons" }, mine), el("p", { class: "note" }, "telemetry.parquet / .csv of gustlab fly, or a recording"),
      file, row("run index", run), el("div", { class: "buttons" }, load, btn("replay-play", "Play", "play"),
        btn("replay-pause", "Pause", "pause"), btn("replay-stop", "Back to live", "stop")),
      row("time", this.seek, this.time), row("speed", speed), this.status);
  }

  async upload(f: File, run: string): Promise<void> {
    const sid = this.session();
    if (!sid) return;
    const q = new URLSearchParams({ name: f.name });
    if (run !== "") q.set("run_index", run);
    this.status.textContent = `loading ${f.name}…`;
    try {
      const r = await fetch(`/replay/${sid}?${q}`, { method: "POST", body: f });
      const body = await r.json();
      if (!r.ok) { this.status.textContent = "replay rejected"; this.onError(body.field, body.message); }
    } catch (e) {
      this.onError("file", `upload failed: ${e}`);
    }
  }

  show(s: ReplayStatus): void {
    if (!s.active) { this.status.textContent = "live simulation (no replay)"; return; }
    this.seek.min = String(s.t_start_s);
    this.seek.max = String(s.t_end_s);
    const run = s.run_index === null ? "" : ` run ${s.run_index} of ${s.runs.length}`;
    const miss = s.missing.length ? ` · not in the file: ${s.missing.join(", ")}` : "";
    this.status.textContent = `replay ${s.source}${run}: ${s.rows} samples, ${fixed(s.t_start_s, 2)}–${fixed(s.t_end_s, 2)} s, ` +
      `${s.playing ? "playing" : "paused"} · vehicle ${s.airframe}${miss}`;
  }

  tick(s: State): void {
    if (!s.replay) return;
    if (!this.dragging && document.activeElement !== this.seek) this.seek.value = String(s.t_s);
    this.time.textContent = `${fixed(s.t_s, 2)} s${s.paused ? " (paused)" : ""}`;
  }
}
