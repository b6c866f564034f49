// Test hooks: the full-precision value Python produced, as a data-value string.
// Numbers as String(x) (the shortest round-trip form), arrays as JSON; "" when there is none.

export const hookNumber = (x: number | null | undefined): string => (x === null || x === undefined ? "" : String(x));

export const hookJson = (x: readonly unknown[] | null | undefined): string =>
  x === null || x === undefined ? "" : JSON.stringify(x);

/** Sets data-value only when it changed (cheap during a drag). */
export function setValue(el: HTMLElement, value: string): void {
  if (el.dataset.value !== value) el.dataset.value = value;
}
