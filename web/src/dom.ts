// Tiny DOM helpers.
export function el<K extends keyof HTMLElementTagNameMap>(tag: K, attrs: Record<string, string> = {}, ...kids: (Node | string)[]): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  for (const k of kids) e.append(k);
  return e;
}

export function num(id: string, value: number, step = "any", min?: number, max?: number): HTMLInputElement {
  const i = el("input", { id, type: "number", step });
  if (min !== undefined) i.min = String(min);
  if (max !== undefined) i.max = String(max);
  i.value = String(value);
  return i;
}

export function row(label: string, ...kids: Node[]): HTMLElement {
  return el("label", { class: "row" }, el("span", {}, label), ...kids);
}
