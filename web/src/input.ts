// Keyboard and gamepad flight. With keep position on, W/A/S/D move the set-point; with keep
// altitude on, R/F move the set-point altitude; what no hold covers is a stick (pitch/roll/yaw
// rate, and thrust around hover when keep altitude is off).
export const KEYS: [string, string][] = [
  ["W / S", "forward / back (set-point +x/−x, or pitch)"],
  ["A / D", "left / right (set-point +y/−y, or roll)"],
  ["R / F", "up / down (set-point altitude, or thrust around hover)"],
  ["Q / E", "yaw left / right"],
  ["Space", "pause / resume"],
  ["Backspace", "reset (also after a crash)"],
  ["C", "next camera"],
];

/** Standard-mapping gamepad buttons and what they do. */
export const PAD_BUTTONS: [number, PadAction, string][] = [
  [0, "keep_altitude", "A: keep altitude on/off"],
  [1, "keep_position", "B: keep position on/off"],
  [2, "keep_attitude", "X: keep attitude on/off"],
  [3, "camera", "Y: next camera"],
  [8, "reset", "Back/Select: reset"],
  [9, "pause", "Start: pause / resume"],
];
export type PadAction = "keep_altitude" | "keep_position" | "keep_attitude" | "camera" | "reset" | "pause";

const held = new Set<string>();
/** The keys that fly (their going down or up changes a stick or the set-point's motion). */
const FLIGHT_KEYS = new Set(["w", "a", "s", "d", "r", "f", "q", "e"]);
const keyListeners: ((t_ms: number) => void)[] = [];
/** Call `f(event time, ms)` when a flight key goes down or up: the pilot sends the new sticks at
 * once instead of at the next drawn frame (a frame takes 30–50 ms with software WebGL). */
export function onFlightKey(f: (t_ms: number) => void): void { keyListeners.push(f); }
const flightKey = (k: string, t: number) => { if (FLIGHT_KEYS.has(k)) for (const f of keyListeners) f(t); };
// Time each key was down, by the events' own clock: the set-point moves by how long a key was
// held, not by how many frames saw it (frames are slow with software WebGL).
const downSince = new Map<string, number>();
const heldMs = new Map<string, number>();
window.addEventListener("keydown", (e) => {
  const tag = (e.target as HTMLElement)?.tagName;
  if (tag === "INPUT" || tag === "SELECT") return;
  const k = e.key.toLowerCase();
  if (held.has(k)) return; // auto-repeat: nothing changed
  held.add(k);
  if (!downSince.has(k)) downSince.set(k, e.timeStamp);
  flightKey(k, e.timeStamp);
});
const release = (k: string, t: number) => {
  const t0 = downSince.get(k);
  if (t0 !== undefined) heldMs.set(k, (heldMs.get(k) ?? 0) + Math.max(0, t - t0));
  downSince.delete(k);
  held.delete(k);
};
window.addEventListener("keyup", (e) => {
  const k = e.key.toLowerCase();
  if (!held.has(k)) return;
  release(k, e.timeStamp);
  flightKey(k, e.timeStamp);
});
window.addEventListener("blur", () => {
  const keys = [...held], t = performance.now();
  for (const k of keys) release(k, t);
  for (const k of keys) flightKey(k, t);
});

/** Seconds `pos` was held minus seconds `neg` was held since the last call for that key. */
export function takeHeldSeconds(pos: string, neg: string): number {
  const now = performance.now();
  const take = (k: string) => {
    let ms = heldMs.get(k) ?? 0;
    heldMs.delete(k);
    const t0 = downSince.get(k);
    if (t0 !== undefined) { ms += Math.max(0, now - t0); downSince.set(k, now); }
    return ms / 1000;
  };
  return take(pos) - take(neg);
}

/** The first pad's axes alone (no keys), dead zone and inversion applied. */
export function padAxes(): Axes {
  const pad = firstPad();
  if (!pad || pad.axes.length < 4) return { fwd: 0, left: 0, up: 0, yaw: 0 };
  const dz = (v: number) => (Math.abs(v) < 0.08 ? 0 : v);
  const sg = (k: keyof Axes) => (invert[k] ? -1 : 1);
  return { yaw: -sg("yaw") * dz(pad.axes[0]), up: -sg("up") * dz(pad.axes[1]), left: -sg("left") * dz(pad.axes[2]),
    fwd: -sg("fwd") * dz(pad.axes[3]) };
}

export function axis(pos: string, neg: string): number {
  return (held.has(pos) ? 1 : 0) - (held.has(neg) ? 1 : 0);
}

export interface Axes { fwd: number; left: number; up: number; yaw: number; }
/** Per-axis sign flips for the pad (saved in the browser). */
export const invert: Record<keyof Axes, boolean> = load();

function load(): Record<keyof Axes, boolean> {
  const d = { fwd: false, left: false, up: false, yaw: false };
  try { return { ...d, ...JSON.parse(localStorage.getItem("gustlab.pad.invert") ?? "{}") }; } catch { return d; }
}
export function saveInvert(): void { localStorage.setItem("gustlab.pad.invert", JSON.stringify(invert)); }

export function firstPad(): Gamepad | null {
  const pads = navigator.getGamepads ? navigator.getGamepads() : [];
  return (pads && Array.from(pads).find((p) => p && p.connected)) || null;
}

/** Key axes plus the first gamepad (left stick: yaw/up-down, right stick: roll/pitch). */
export function readAxes(): Axes {
  const p = padAxes();
  const c = (v: number) => Math.max(-1, Math.min(1, v));
  return { fwd: c(axis("w", "s") + p.fwd), left: c(axis("a", "d") + p.left), up: c(axis("r", "f") + p.up),
    yaw: c(axis("q", "e") + p.yaw) };
}

let wasDown: boolean[] = [];
/** Pad actions whose button went down since the last call. */
export function padPresses(): PadAction[] {
  const pad = firstPad();
  if (!pad) { wasDown = []; return []; }
  const out: PadAction[] = [];
  for (const [i, action] of PAD_BUTTONS) {
    const down = !!pad.buttons[i]?.pressed;
    if (down && !wasDown[i]) out.push(action);
    wasDown[i] = down;
  }
  return out;
}
