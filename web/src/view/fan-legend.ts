// The fan's legend over the stage (mode=fan): what each colour means, in words, with the count
// of rays, and the number of rays N (1 … 100,000, kept in the hash as rays=N).
// Plain DOM, text through textContent only.
import "./fan-legend.css";
import { effect } from "@preact/signals-core";
import { FAN_CODES, fittedConeDegrees, type FanCode } from "../state/fan";
import { MAX_CONE, MAX_RAYS } from "../state/settings";
import type { Actions } from "../state/actions";
import type { Store } from "../state/store";
import { cssVar, type ColorName } from "../state/palette";

/** Colour token per code, in FAN_CODES order (parallel/degenerate rays have no point to draw). */
export const FAN_COLORS = ["fanInside", "fanU", "fanV", "fanSum"] as const satisfies readonly ColorName[];

const ROWS: { code: FanCode; text: string; testid: string }[] = [
  { code: "inside", text: "hit: inside the triangle", testid: "inside" },
  { code: "u < 0", text: "miss: u < 0", testid: "u-negative" },
  { code: "v < 0", text: "miss: v < 0", testid: "v-negative" },
  { code: "u + v > 1", text: "miss: u + v > 1", testid: "sum-above-one" },
  { code: "parallel", text: "parallel to the plane", testid: "parallel" },
];

export function mountFanLegend(root: HTMLElement, store: Store, actions: Actions): () => void {
  const box = document.createElement("div");
  box.className = "rt-fan-legend";
  box.dataset.testid = "fan";
  box.setAttribute("aria-label", "Ray fan legend");

  const label = document.createElement("label");
  label.className = "rt-fan-count";
  label.append("Rays N = ");
  const input = document.createElement("input");
  input.type = "number";
  input.min = "1";
  input.max = String(MAX_RAYS);
  input.step = "1";
  input.dataset.testid = "fan-rays";
  label.append(input);
  input.addEventListener("change", () => {
    const n = Math.round(Number(input.value));
    if (!actions.setRays(n).ok) input.value = String(store.settings.peek().rays);
  });

  // The cone: fitted to the triangle (auto), or a half-angle the user picks.
  const coneRow = document.createElement("div");
  coneRow.className = "rt-fan-cone";
  const coneLabel = document.createElement("label");
  coneLabel.append("Cone ½-angle ");
  const cone = document.createElement("input");
  cone.type = "range";
  cone.min = "1";
  cone.max = String(MAX_CONE);
  cone.step = "1";
  cone.dataset.testid = "fan-cone";
  coneLabel.append(cone);
  const coneText = document.createElement("span");
  coneText.dataset.testid = "fan-cone-text";
  const auto = document.createElement("button");
  auto.type = "button";
  auto.textContent = "fit";
  auto.title = "Fit the cone to the triangle as seen from P";
  auto.dataset.testid = "fan-cone-auto";
  cone.addEventListener("input", () => actions.setCone(Number(cone.value)));
  auto.addEventListener("click", () => actions.setCone(null));
  coneRow.append(coneLabel, coneText, auto);

  const list = document.createElement("ul");
  const counts = new Map<FanCode, HTMLElement>();
  for (const row of ROWS) {
    const item = document.createElement("li");
    const swatch = document.createElement("span");
    swatch.className = "rt-fan-swatch";
    const index = FAN_CODES.indexOf(row.code);
    const color = FAN_COLORS[index as 0 | 1 | 2 | 3];
    if (color) swatch.style.background = cssVar(color);
    else swatch.classList.add("rt-fan-swatch--none");
    const text = document.createElement("span");
    text.textContent = row.text;
    const count = document.createElement("span");
    count.className = "rt-fan-n";
    count.dataset.testid = `fan-${row.testid}`;
    counts.set(row.code, count);
    item.append(swatch, text, count);
    list.append(item);
  }
  const note = document.createElement("p");
  note.className = "rt-fan-note";
  note.textContent = "faint: crossing behind P";
  const time = document.createElement("p");
  time.className = "rt-fan-note";
  box.append(label, coneRow, list, note, time);
  root.append(box);

  const stop = effect(() => {
    const on = store.settings.value.mode === "fan";
    box.hidden = !on;
    const { rays, cone: degrees } = store.settings.value;
    const scene = store.scene.value;
    if (document.activeElement !== input) input.value = String(rays);
    const fitted = fittedConeDegrees(scene);
    if (document.activeElement !== cone) cone.value = String(Math.round(degrees ?? fitted));
    coneText.textContent = degrees === null ? ` ${Math.round(fitted)}° (fitted to the triangle)` : ` ${degrees}°`;
    auto.disabled = degrees === null;
    const fan = store.fan.value;
    const current = store.fanCurrent.value;
    box.dataset.current = String(current);
    box.dataset.count = fan ? String(fan.count) : "";
    box.dataset.scene = fan ? JSON.stringify(fan.scene) : "";
    for (const [code, el] of counts) {
      const n = fan ? fan.counts[code] : null;
      el.textContent = n === null ? "…" : n.toLocaleString("en-US");
      el.dataset.value = n === null ? "" : String(n);
    }
    time.textContent = fan
      ? `${fan.count.toLocaleString("en-US")} rays solved by numpy in ${fan.ms.toFixed(1)} ms`
      : "solving…";
  });
  return () => {
    stop();
    box.remove();
  };
}
