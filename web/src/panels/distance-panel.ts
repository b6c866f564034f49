// Distance mode's panel (the lecture's last section): the foot of the perpendicular with its
// (α, u, v), the closest point of the triangle, the distance and the region that holds it.
// Every number is Python's closest_point; carries the distance / closest / region test hooks.
import { effect } from "@preact/signals-core";
import type { Region } from "../state/result";
import type { Store } from "../state/store";
import { h, mathText, setText } from "../ui/dom";
import { showNumber, showVec } from "./text";
import { hookJson, hookNumber, setValue } from "./hooks";

const REGION_TEXT: Record<Region, string> = {
  face: "the face: the foot of the perpendicular is inside the triangle",
  e12: "the edge v1v2 (e12)",
  e13: "the edge v1v3 (e13)",
  e23: "the edge v2v3",
  v1: "the vertex v1",
  v2: "the vertex v2",
  v3: "the vertex v3",
};

export function mountDistancePanel(root: HTMLElement, store: Store): () => void {
  const row = (label: string, testid: string) => {
    const value = h("dd", { "data-testid": testid, "data-value": "" });
    return { dt: h("dt", {}, ...mathText(label)), value };
  };
  const foot = row("foot of the perpendicular (r = n̂)", "foot");
  const fuv = row("its α, u, v", "foot-uv");
  const closest = row("closest point of the triangle", "closest");
  const distance = row("distance", "distance");
  const region = row("it lies on", "region");
  const list = h("dl", { class: "dist-list" });
  for (const r of [foot, fuv, closest, distance, region]) list.append(r.dt, r.value);
  root.replaceChildren(h("h2", {}, "Distance from P to the triangle"), list);

  const stop = effect(() => {
    const on = store.settings.value.mode === "distance";
    root.hidden = !on;
    if (!on) return;
    const result = store.result.value;
    const c = result?.ok ? result.closest : null;
    if (!c || c.status !== "ok") {
      for (const r of [foot, fuv, closest, distance, region]) {
        setText(r.value, result?.ok ? "— (a degenerate triangle has no plane)" : "—");
        setValue(r.value, "");
      }
      return;
    }
    setText(foot.value, showVec(c.foot));
    setValue(foot.value, hookJson(c.foot));
    setText(fuv.value, `α = ${showNumber(c.alpha)}, u = ${showNumber(c.u)}, v = ${showNumber(c.v)}`);
    setValue(fuv.value, hookJson([c.alpha, c.u, c.v] as number[]));
    setText(closest.value, showVec(c.closest));
    setValue(closest.value, hookJson(c.closest));
    setText(distance.value, showNumber(c.distance));
    setValue(distance.value, hookNumber(c.distance));
    region.value.replaceChildren(...mathText(c.region ? REGION_TEXT[c.region] : "—"));
    setValue(region.value, c.region ?? "");
  });
  return () => {
    stop();
    root.replaceChildren();
  };
}
