// Numbers from the server as text and plot values. The page survives any State it receives:
// null (how JSON carries NaN and ±inf), NaN or a huge number never throws and never stops drawing.

/** `x` with `digits` decimals; "–" for anything not a finite number, exponent form when huge. */
export function fixed(x: unknown, digits: number): string {
  if (typeof x !== "number" || !Number.isFinite(x)) return "–";
  return Math.abs(x) >= 1e9 ? x.toExponential(2) : x.toFixed(digits);
}

/** A value uPlot can scale: finite and within ±1e12, else null (a gap in the line). */
export function plotValue(x: unknown): number | null {
  return typeof x === "number" && Number.isFinite(x) && Math.abs(x) <= 1e12 ? x : null;
}

/** True if every entry (a number or an array of numbers) is finite and within ±`limit`. */
export function within(limit: number, ...xs: unknown[]): boolean {
  const ok = (v: unknown) => typeof v === "number" && Number.isFinite(v) && Math.abs(v) <= limit;
  return xs.every((x) => (Array.isArray(x) ? x.every(ok) : ok(x)));
}

/** Euclidean length; NaN unless every component is a finite number. */
export function norm(v: unknown): number {
  return Array.isArray(v) && within(Infinity, v) ? Math.hypot(...(v as number[])) : NaN;
}
