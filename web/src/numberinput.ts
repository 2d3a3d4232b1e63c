// A number typed in an input, checked against its field's range from the engine's config schema
// (Hello.settings_fields, Hello.gain_fields): the page refuses what the schema refuses and names
// the config field; the server checks again.

/** What the check needs of a field: its config path, name, kind and range (null: no bound). */
export interface NumberField {
  path: string;
  name: string;
  kind: string;
  min: number | null;
  min_inclusive: boolean;
  max: number | null;
  max_inclusive: boolean;
}

/** The value typed for ``f``, or why it cannot be sent (named by its config path). */
export function readNumberInput(f: NumberField, text: string): { value: number } | { error: string } {
  const t = text.trim();
  if (t === "") return { error: `${f.path}: empty; enter ${f.kind === "int" ? "an integer" : "a number"}` };
  const v = Number(t);
  if (!Number.isFinite(v)) return { error: `${f.path} = ${t}: not a finite number` };
  if (f.kind === "int" && !Number.isInteger(v)) return { error: `${f.path} = ${t}: not an integer` };
  const low = f.min !== null && (f.min_inclusive ? v < f.min : v <= f.min);
  const high = f.max !== null && (f.max_inclusive ? v > f.max : v >= f.max);
  if (low || high) {
    const lo = f.min === null ? "" : `${f.min} ${f.min_inclusive ? "≤" : "<"} `;
    const hi = f.max === null ? "" : ` ${f.max_inclusive ? "≤" : "<"} ${f.max}`;
    return { error: `${f.path} = ${t}: allowed ${lo}${f.name}${hi}` };
  }
  return { value: v };
}
