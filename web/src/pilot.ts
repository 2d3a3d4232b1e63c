// The pilot's inputs → messages. Keys and pad move the set-point where a hold covers the axis
// (keep position: x/y; keep altitude: z) and are sticks where none does; the thrust stick is
// centred on the hover thrust the server reports, so switching keep altitude off hovers.
// The page owns the set-point while it moves it: the server's echo of an older set-point does
// not overwrite it (it would slow the keys down).
import type { Connection } from "./connection";
import { padAxes, readAxes, takeHeldSeconds } from "./input";
import type { ControlState } from "./protocol";

export const SETPOINT_SPEED_MPS = 3; // W/A/S/D with keep position
export const CLIMB_SPEED_MPS = 2; // R/F with keep altitude
/** A key event sends at once unless the last key event's send left less than this ago (then the
 * next frame sends the newest sticks): a burst of key events does not flood the socket. The server
 * applies sticks at its 60 Hz tick, so a closer pair would only overwrite one another there. */
export const MIN_KEY_SEND_GAP_MS = 15;

export class Pilot {
  setpoint: [number, number, number] = [0, 0, 15];
  private pending: [number, number, number] | null = null;
  private dirty = false;
  private lastSent = 0;
  private lastKeySent = -Infinity;
  private lastSticks = "";
  private lastSetpointSent = 0;
  private seq = 0;
  private lastTick = NaN;
  /** Event time (ms) of the earliest key change not yet sent: the latency of a stick starts at its key. */
  private inputAt: number | null = null;
  /** seq → time (ms) of the stick messages not yet seen in a State: the key event's time for a key's
   * change, else the send time. */
  readonly pendingSticks = new Map<number, number>();

  constructor(private conn: Connection) {}

  /** A ControlUpdate/Hello: adopt the server's set-point unless the page has moved it since:
   * while a sent set-point is not yet echoed (or a move is not yet sent), echoes are older values. */
  adopt(c: ControlState): void {
    const sp = c.setpoint_position_m;
    if (this.pending && sp.every((v, i) => v === this.pending![i])) this.pending = null;
    if (!this.pending && !this.dirty) this.setpoint = [...sp];
  }

  /** A rejected set-point is never echoed: stop waiting for it. */
  rejected(): void { this.pending = null; }

  /** Thrust stick 0..1 for an up/down axis −1..1 around the hover stick. */
  static thrust(up: number, hover: number): number {
    const h = Math.min(0.95, Math.max(0.05, hover));
    return Math.max(0, Math.min(1, up >= 0 ? h + (1 - h) * 0.6 * up : h * (1 + 0.6 * up)));
  }

  /** A flight key went down or up at `t_ms` (its event's time): send now, not at the next frame. */
  key(c: ControlState, t_ms: number): void {
    this.inputAt = Math.min(this.inputAt ?? t_ms, t_ms);
    const now = performance.now();
    if (now - this.lastKeySent < MIN_KEY_SEND_GAP_MS) return; // the next frame sends it
    this.lastKeySent = now;
    this.tick(c, now);
  }

  /** Called every frame while live and on a flight key. The set-point moves by the wall time
   * since the last call (not the frame time, which the renderer caps): slow frames do not slow
   * the keys. A stick message leaves when the sticks changed, else every 250 ms. */
  tick(c: ControlState, now: number): void {
    const dt = Number.isFinite(this.lastTick) ? Math.min(0.5, (now - this.lastTick) / 1000) : 0;
    this.lastTick = now;
    const a = readAxes(), pad = padAxes();
    // Metres of set-point travel: key seconds held (exact) plus the pad's deflection × frame time.
    const fwd = takeHeldSeconds("w", "s") + pad.fwd * dt, left = takeHeldSeconds("a", "d") + pad.left * dt;
    const up = takeHeldSeconds("r", "f") + pad.up * dt;
    const moveXY = c.keep_position && (fwd || left);
    const moveZ = c.keep_altitude && up;
    if (moveXY || moveZ) {
      const sp = this.setpoint;
      this.setpoint = [
        sp[0] + (c.keep_position ? SETPOINT_SPEED_MPS * fwd : 0),
        sp[1] + (c.keep_position ? SETPOINT_SPEED_MPS * left : 0),
        Math.max(0, sp[2] + (c.keep_altitude ? CLIMB_SPEED_MPS * up : 0))];
      this.dirty = true;
    }
    if (this.dirty && now - this.lastSetpointSent > 50) this.sendSetpoint(c, now);
    const sticks = {
      // null while the hold has it: a stick sent just before the hold went off must not cut the thrust
      thrust: c.keep_altitude ? null : Pilot.thrust(a.up, c.hover_thrust_stick),
      pitch: c.keep_position ? 0 : 0.5 * a.fwd,
      roll: c.keep_position ? 0 : -0.5 * a.left,
      yaw_rate: a.yaw,
    };
    const key = JSON.stringify(sticks);
    const changedAt = key === this.lastSticks ? null : Math.min(now, this.inputAt ?? now);
    this.inputAt = null;
    if (changedAt === null && now - this.lastSent < 250) return;
    this.lastSticks = key; this.lastSent = now;
    this.seq++;
    this.pendingSticks.set(this.seq, changedAt ?? now);
    if (this.pendingSticks.size > 50) this.pendingSticks.delete(this.pendingSticks.keys().next().value as number);
    this.conn.send({ type: "manual", ...sticks, seq: this.seq });
  }

  private sendSetpoint(c: ControlState, now: number): void {
    this.lastSetpointSent = now;
    this.pending = [...this.setpoint];
    this.dirty = false;
    this.conn.send({ type: "setpoint", position_m: this.setpoint, yaw_deg: c.setpoint_yaw_deg });
  }

  /** Forget stick history (a new session). */
  restart(): void { this.lastSticks = ""; this.pendingSticks.clear(); this.pending = null; this.dirty = false; this.inputAt = null; }
}
