// A slider on a log scale: its position is log10(value / reference) in −2…2, so it spans
// 0.01× to 100× of the reference with equal travel per decade.
import { el } from "./dom";

export const DECADES = 2;

export function logSlider(id: string, reference: number, value: number, onInput: (v: number) => void):
  { input: HTMLInputElement; set: (v: number) => void; value: () => number } {
  const input = el("input", { id, type: "range", min: String(-DECADES), max: String(DECADES), step: "0.01",
    title: `log scale: ${(reference / 100).toPrecision(2)} … ${(reference * 100).toPrecision(2)}` });
  const of = (pos: number) => Number((reference * Math.pow(10, pos)).toPrecision(4));
  const set = (v: number) => { input.value = String(v > 0 ? Math.log10(v / reference) : -DECADES); };
  set(value);
  input.addEventListener("input", () => onInput(of(+input.value)));
  return { input, set, value: () => of(+input.value) };
}
