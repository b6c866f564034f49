// The (u, v) plane as a 2D inset (SVG): the reference triangle u ≥ 0, v ≥ 0, u + v ≤ 1, the three
// outside half-planes shaded and labelled, and Python's (u, v) as a dot. Dragging the dot moves
// P parallel to the triangle's plane (r kept), so the crossing in 3D follows: one thing, two views.
import { effect } from "@preact/signals-core";
import { showNumber } from "../panels/text";
import type { Actions } from "../state/actions";
import { dragGrain } from "../state/precision";
import type { Store } from "../state/store";
import type { Vec3 } from "../state/scene";
import { UV_MAX, UV_MIN, UV_SIZE, clampUv, moveAlongPlane, svgToUv, uvToSvg } from "./uv-math";

const NS = "http://www.w3.org/2000/svg";

function el<K extends keyof SVGElementTagNameMap>(
  tag: K,
  attrs: Record<string, string | number>,
  text?: string,
): SVGElementTagNameMap[K] {
  const node = document.createElementNS(NS, tag);
  for (const [k, v] of Object.entries(attrs)) node.setAttribute(k, String(v));
  if (text !== undefined) node.textContent = text;
  return node;
}

const pts = (...uv: [number, number][]) => uv.map(([u, v]) => uvToSvg(u, v).join(",")).join(" ");

export function mountUvInset(root: HTMLElement, store: Store, actions: Actions): () => void {
  const svg = el("svg", {
    viewBox: `-28 -8 ${UV_SIZE + 36} ${UV_SIZE + 36}`,
    class: "uv-svg",
    role: "img",
    "aria-label": "The (u, v) plane: the triangle is u ≥ 0, v ≥ 0, u + v ≤ 1",
  });
  const [lo, hi] = [UV_MIN, UV_MAX];
  // The outside half-planes (they overlap in the corners, which are outside twice).
  svg.append(
    el("polygon", { points: pts([lo, lo], [0, lo], [0, hi], [lo, hi]), class: "uv-out uv-out-u" }),
    el("polygon", { points: pts([lo, lo], [hi, lo], [hi, 0], [lo, 0]), class: "uv-out uv-out-v" }),
    el("polygon", { points: pts([1 - lo, lo], [hi, lo], [hi, hi], [lo, hi], [lo, 1 - lo]), class: "uv-out uv-out-s" }),
    el("polygon", { points: pts([0, 0], [1, 0], [0, 1]), class: "uv-tri" }),
  );
  // Coloured by lesson.css from the theme's variables: u runs along e12, v along e13.
  const axis = (a: [number, number], b: [number, number], cls: string) => {
    const [x1, y1] = uvToSvg(...a);
    const [x2, y2] = uvToSvg(...b);
    return el("line", { x1, y1, x2, y2, class: `uv-edge ${cls}` });
  };
  svg.append(axis([0, 0], [1, 0], "uv-edge-u"), axis([0, 0], [0, 1], "uv-edge-v"));
  const label = (u: number, v: number, text: string, cls = "uv-label") => {
    const [x, y] = uvToSvg(u, v);
    return el("text", { x, y, class: cls, "text-anchor": "middle" }, text);
  };
  svg.append(
    label(-0.38, 0.5, "u < 0"),
    label(0.5, -0.45, "v < 0"),
    label(1.15, 1.05, "u + v > 1"),
    label(0, -0.12, "v1", "uv-vertex"),
    label(1, -0.12, "v2", "uv-vertex"),
    label(-0.1, 1.03, "v3", "uv-vertex"),
    label(1.05, 0.1, "u", "uv-axis"),
    label(0.1, 1.15, "v", "uv-axis"),
  );
  const dot = el("circle", { r: 9, class: "uv-dot", "data-testid": "uv-dot" });
  dot.setAttribute("tabindex", "-1");
  svg.append(dot);
  const readout = document.createElement("p");
  readout.className = "uv-readout";
  readout.dataset.testid = "uv-readout";
  const title = document.createElement("h2");
  title.textContent = "The (u, v) plane";
  root.replaceChildren(title, svg, readout);

  const stop = effect(() => {
    const result = store.result.value;
    const distance = store.settings.value.mode === "distance";
    const src = result?.ok ? (distance ? result.closest : result.intersect) : null;
    const u = src?.u ?? null;
    const v = src?.v ?? null;
    dot.style.display = u === null || v === null ? "none" : "";
    if (u === null || v === null) {
      readout.textContent = result?.ok ? "No (u, v): the ray does not cross the plane at one point." : "";
      dot.dataset.u = dot.dataset.v = "";
      return;
    }
    const [x, y] = uvToSvg(clampUv(u), clampUv(v));
    dot.setAttribute("cx", String(x));
    dot.setAttribute("cy", String(y));
    dot.dataset.u = String(u);
    dot.dataset.v = String(v);
    readout.textContent = `u = ${showNumber(u)}, v = ${showNumber(v)}, u + v = ${showNumber(u + v)}`;
  });

  // Drag: the move is relative to where the drag began, so a lagging answer never makes it jump.
  let start: { u: number; v: number; P: Vec3; e12: Vec3; e13: Vec3; grain: number } | null = null;
  const toUv = (event: PointerEvent): [number, number] => {
    const pt = svg.createSVGPoint();
    pt.x = event.clientX;
    pt.y = event.clientY;
    const local = pt.matrixTransform(svg.getScreenCTM()!.inverse());
    return svgToUv(local.x, local.y);
  };
  const onDown = (event: PointerEvent) => {
    const result = store.result.value;
    if (!result?.ok) return;
    const src = store.settings.value.mode === "distance" ? result.closest : result.intersect;
    if (src.u === null || src.v === null) return;
    event.preventDefault();
    if (!actions.startDrag("P").ok) return; // P is fixed by this page: the notice says so
    dot.setPointerCapture(event.pointerId);
    const [u, v] = toUv(event);
    const scene = store.scene.peek();
    start = { u, v, P: scene.P, e12: result.intersect.e12, e13: result.intersect.e13, grain: dragGrain(scene) };
  };
  const onMove = (event: PointerEvent) => {
    if (!start) return;
    const [u, v] = toUv(event);
    actions.setHandle("P", moveAlongPlane(start.P, start.e12, start.e13, u - start.u, v - start.v, start.grain));
  };
  const onUp = () => {
    if (!start) return;
    start = null;
    actions.endDrag();
  };
  dot.addEventListener("pointerdown", onDown);
  dot.addEventListener("pointermove", onMove);
  dot.addEventListener("pointerup", onUp);
  dot.addEventListener("pointercancel", onUp);
  return () => {
    stop();
    root.replaceChildren();
  };
}
