// Keyboard and gamepad flight. With keep position on, the keys move the set-point; otherwise
// they are sticks (pitch/roll/yaw rate, and thrust when keep altitude is off).
export const KEYS: [string, string][] = [
  ["W / S", "forward / back (set-point +x/−x, or pitch)"],
  ["A / D", "left / right (set-point +y/−y, or roll)"],
  ["R / F", "up / down (set-point altitude, or thrust)"],
  ["Q / E", "yaw left / right"],
  ["Space", "pause / resume"],
  ["Backspace", "reset"],
  ["C", "next camera"],
];

export interface Sticks { thrust: number; roll: number; pitch: number; yaw_rate: number; }

const held = new Set<string>();
window.addEventListener("keydown", (e) => {
  if ((e.target as HTMLElement)?.tagName === "INPUT" || (e.target as HTMLElement)?.tagName === "SELECT") return;
  held.add(e.key.toLowerCase());
});
window.addEventListener("keyup", (e) => held.delete(e.key.toLowerCase()));
window.addEventListener("blur", () => held.clear());

export function axis(pos: string, neg: string): number {
  return (held.has(pos) ? 1 : 0) - (held.has(neg) ? 1 : 0);
}

/** Key axes plus the first gamepad (left stick: yaw/thrust, right stick: roll/pitch). */
export function readAxes(): { fwd: number; left: number; up: number; yaw: number } {
  let fwd = axis("w", "s"), left = axis("a", "d"), up = axis("r", "f"), yaw = axis("q", "e");
  const pads = navigator.getGamepads ? navigator.getGamepads() : [];
  const pad = pads && Array.from(pads).find((p) => p);
  if (pad && pad.axes.length >= 4) {
    const dz = (v: number) => (Math.abs(v) < 0.08 ? 0 : v);
    yaw += -dz(pad.axes[0]); up += -dz(pad.axes[1]); left += -dz(pad.axes[2]); fwd += -dz(pad.axes[3]);
  }
  const c = (v: number) => Math.max(-1, Math.min(1, v));
  return { fwd: c(fwd), left: c(left), up: c(up), yaw: c(yaw) };
}
