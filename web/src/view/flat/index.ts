// The view where WebGL is missing (turned off, a blocklisted GPU, a remote desktop): a plain SVG
// drawing in the 3D view's place. The face-on view (along −n) over a side view (the plane
// edge-on), sharing one horizontal axis; v1 v2 v3, P and the tip of r are dragged with the
// pointer through the same actions as in 3D. No three.js here, so this chunk stays small.
import "./flat.css";
import { effect, signal } from "@preact/signals-core";
import type { Actions } from "../../state/actions";
import { cssVar, type ColorToken } from "../../state/palette";
import { handlePosition, type HandleName, type Vec3 } from "../../state/scene";
import type { Store } from "../../state/store";
import type { FanResult } from "../../state/fan";
import { FAN_COLORS, mountFanLegend } from "../fan-legend";
import type { ViewHandle } from "../index";
import { cross, draggedValue, normalDisplayLength, snapStep, sub } from "../math";
import type { Quality } from "../quality";
import {
  draggedTo,
  facePx,
  fitLayout,
  fits,
  planeFrame,
  sameAxes,
  sidePx,
  toFrame,
  type FlatLayout,
  type PlaneFrame,
} from "./geometry";

const NS = "http://www.w3.org/2000/svg";
const CAPTION_PX = 22;
const MARGIN_PX = 26;
const HANDLE_PX = 9;
/** Below this height (a small embedded frame) only the face-on drawing is shown. */
const MIN_TWO_VIEWS_PX = 260;
/** The ray is drawn this many scene sizes long each way: past any edge of the drawing. */
const RAY_REACH = 50;

export interface FlatViewOptions {
  /** Why there is no 3D view, in a few words ("this browser has WebGL turned off"). */
  reason: string;
  /** The renderer's error, if it threw (shown as the line's tooltip). */
  detail?: string;
}

type View = "face" | "side";

function el<K extends keyof SVGElementTagNameMap>(
  tag: K,
  attrs: Record<string, string | number | undefined>,
  ...children: (Node | string)[]
): SVGElementTagNameMap[K] {
  const node = document.createElementNS(NS, tag);
  for (const [k, v] of Object.entries(attrs)) if (v !== undefined) node.setAttribute(k, String(v));
  node.append(...children);
  return node;
}

/** A label in the lecture's notation: "v" with subscript "1" reads as textContent "v1". */
function label(x: number, y: number, text: string, sub: string, color: ColorToken, anchor = "start"): SVGTextElement {
  const t = el("text", {
    x,
    y,
    class: "rt-flat-label",
    "text-anchor": anchor,
    "data-label": text + sub,
    style: `fill: ${cssVar(color)}`,
  });
  t.append(el("tspan", { class: "rt-flat-symbol" }, text));
  if (sub) t.append(el("tspan", { class: "rt-flat-sub", dy: "0.3em" }, sub));
  return t;
}

function arrow(from: [number, number], to: [number, number], color: ColorToken, cls = ""): SVGGElement {
  const [dx, dy] = [to[0] - from[0], to[1] - from[1]];
  const len = Math.hypot(dx, dy);
  const g = el("g", { class: `rt-flat-arrow ${cls}`, style: `stroke: ${cssVar(color)}; fill: ${cssVar(color)}` });
  g.append(el("line", { x1: from[0], y1: from[1], x2: to[0], y2: to[1] }));
  if (len > 4) {
    const [ux, uy] = [dx / len, dy / len];
    const head = Math.min(11, len * 0.6);
    const base = [to[0] - ux * head, to[1] - uy * head];
    const w = head * 0.45;
    const points = [to, [base[0]! - uy * w, base[1]! + ux * w], [base[0]! + uy * w, base[1]! - ux * w]];
    g.append(el("polygon", { points: points.map((p) => p.join(",")).join(" "), class: "rt-flat-head" }));
  }
  return g;
}

const line = (a: [number, number], b: [number, number], cls: string, color: ColorToken) =>
  el("line", { x1: a[0], y1: a[1], x2: b[0], y2: b[1], class: cls, style: `stroke: ${cssVar(color)}` });

/** A point in the label's direction, `gap` pixels from `p`, away from `from`. */
function away(p: [number, number], from: [number, number], gap: number): [number, number] {
  const [dx, dy] = [p[0] - from[0], p[1] - from[1]];
  const len = Math.hypot(dx, dy);
  return len < 1 ? [p[0] + gap, p[1] - gap] : [p[0] + (dx / len) * gap, p[1] + (dy / len) * gap + 5];
}

/**
 * The fan's crossings on the plane, one path of dots per colour (a dot is a zero-length round
 * stroke), faint where the plane is crossed behind P, as in the 3D view.
 */
function fanPaths(fan: FanResult, current: boolean, px: (p: Vec3) => [number, number]): SVGPathElement[] {
  const d = FAN_COLORS.map(() => ["", ""]);
  for (let i = 0; i < fan.count; i++) {
    const code = fan.code[i]!;
    if (code >= FAN_COLORS.length) continue; // parallel or degenerate: no crossing to draw
    const p: Vec3 = [fan.point[3 * i]!, fan.point[3 * i + 1]!, fan.point[3 * i + 2]!];
    if (!Number.isFinite(p[0])) continue;
    const [x, y] = px(p);
    d[code]![fan.behind[i] ? 1 : 0] += `M${x.toFixed(1)} ${y.toFixed(1)}h0`;
  }
  return d.flatMap(([ahead, behind], k) =>
    [ahead, behind].map((path, faint) =>
      el("path", {
        d: path || "M0 0",
        class: "rt-flat-fan",
        opacity: (faint ? 0.3 : 0.85) * (current ? 1 : 0.5),
        style: `stroke: ${cssVar(FAN_COLORS[k]!)}`,
        "data-name": faint ? undefined : `fan-${k}`,
      }),
    ),
  );
}

/** r beside the middle of its arrow, on the side away from the centroid (and the normal). */
function rLabel(P: [number, number], tip: [number, number], centroid: [number, number]): SVGTextElement {
  const mid: [number, number] = [(P[0] + tip[0]) / 2, (P[1] + tip[1]) / 2];
  const [dx, dy] = [tip[0] - P[0], tip[1] - P[1]];
  const len = Math.hypot(dx, dy) || 1;
  let [nx, ny] = [-dy / len, dx / len];
  if (nx * (centroid[0] - mid[0]) + ny * (centroid[1] - mid[1]) > 0) [nx, ny] = [-nx, -ny];
  const [x, y] = [mid[0] + nx * 14, mid[1] + ny * 14 + 5];
  return label(x, y, "r", "", "r", nx < -0.3 ? "end" : nx > 0.3 ? "start" : "middle");
}

/** The computed colour of an SVG element's fill or stroke as #rrggbb. */
function hexOf(css: string): string | null {
  const m = /(\d+)\D+(\d+)\D+(\d+)/.exec(css);
  return m ? "#" + [m[1], m[2], m[3]].map((x) => Number(x).toString(16).padStart(2, "0")).join("") : null;
}

const HANDLE_COLOR: Record<HandleName, ColorToken> = { v1: "triangle", v2: "triangle", v3: "triangle", P: "P", r: "r" };

export function mountFlatView(
  container: HTMLElement,
  store: Store,
  actions: Actions,
  options: FlatViewOptions,
): ViewHandle {
  if (getComputedStyle(container).position === "static") container.style.position = "relative";
  const root = document.createElement("div");
  root.className = "rt-view rt-flat";
  root.dataset.testid = "view";
  root.dataset.kind = "flat";
  const why = document.createElement("p");
  why.className = "rt-flat-why";
  why.dataset.testid = "view-fallback";
  why.textContent = `3D view unavailable: ${options.reason} — showing a flat drawing instead.`;
  if (options.detail) why.title = options.detail;
  const note = document.createElement("p");
  note.className = "rt-flat-note";
  note.dataset.testid = "view-flat-note";
  const svg = el("svg", {
    class: "rt-flat-svg",
    role: "img",
    "aria-label": "The triangle seen face-on (along −n) and from the side, with P, the ray and the crossing p",
  });
  // The SVG fills a box sized by the layout, never by its own viewBox.
  const holder = document.createElement("div");
  holder.className = "rt-flat-holder";
  holder.append(svg);
  root.append(why, holder, note);
  container.append(root);

  const size = signal({ width: 1, height: 1 });
  const answerShown = signal(true);
  const observer = new ResizeObserver(() => {
    const box = holder.getBoundingClientRect();
    if (box.width !== size.peek().width || box.height !== size.peek().height)
      size.value = { width: Math.max(1, box.width), height: Math.max(1, box.height) };
  });
  observer.observe(holder);

  let frame: PlaneFrame | null = null;
  let layout: FlatLayout | null = null;
  /** Where each handle was drawn last (viewport-independent SVG pixels), for screenPosition. */
  const drawn = new Map<string, SVGCircleElement>();

  interface Drag {
    name: HandleName;
    view: View;
    pointerId: number;
    x: number;
    y: number;
    start: Vec3;
  }
  let drag: Drag | null = null;

  const stop = effect(() => {
    const scene = store.scene.value;
    const result = store.result.value;
    const late = store.late.value;
    const mode = store.settings.value.mode;
    const dragging = store.dragging.value;
    const shown = answerShown.value;
    const fan = mode === "fan" ? store.fan.value : null;
    const fanCurrent = store.fanCurrent.value;
    const { width, height } = size.value;
    svg.setAttribute("viewBox", `0 0 ${width} ${height}`);
    root.dataset.mode = mode;

    const distance = mode === "distance";
    const solid = mode === "solid";
    const names: HandleName[] = solid ? ["P", "r"] : distance ? ["v1", "v2", "v3", "P"] : ["v1", "v2", "v3", "P", "r"];
    const x = result?.ok ? result.intersect : null;
    const c = result?.ok ? result.closest : null;
    const crossing = shown && !distance && !solid && x?.point ? x.point : null;
    const closest = shown && distance && c?.closest ? c.closest : null;
    const foot = shown && distance && c?.foot ? c.foot : null;

    // The frame and the fit stay put during a drag (the handle stays under the pointer) and
    // while everything still fits; otherwise they follow the scene.
    const next = planeFrame(scene.v1, scene.v2, scene.v3);
    const world = names.map((n) => handlePosition(scene, n));
    if (crossing) {
      const sizeOf = Math.max(...world.map((p) => Math.hypot(...sub(p, next.origin))));
      if (Math.hypot(...sub(crossing, next.origin)) < 3 * sizeOf) world.push(crossing);
    }
    for (const p of [closest, foot]) if (p) world.push(p);
    if (!dragging || !frame || !layout) {
      const fresh = fitLayout(
        world.map((p) => toFrame(next, p)),
        { width, height, caption: CAPTION_PX, margin: MARGIN_PX, side: height >= MIN_TWO_VIEWS_PX },
      );
      const keep =
        frame &&
        layout &&
        layout.width === width &&
        layout.height === height &&
        sameAxes(frame, next) &&
        layout.k < fresh.k * 1.6 &&
        fits(
          layout,
          world.map((p) => toFrame(frame!, p)),
          HANDLE_PX,
        );
      if (!keep) {
        frame = next;
        layout = fresh;
      }
    }
    const F = frame!;
    const L = layout!;
    const at = (v: View, p: Vec3) => (v === "face" ? facePx(L, toFrame(F, p)) : sidePx(L, toFrame(F, p)));

    drawn.clear();
    const parts: Node[] = [];
    const box = (v: View) => (v === "face" ? L.face : L.side);
    const views: View[] = L.side.height > 0 ? ["face", "side"] : ["face"];
    for (const v of views) {
      const b = box(v);
      parts.push(el("rect", { x: 1, y: b.top, width: Math.max(0, width - 2), height: b.height, class: "rt-flat-box" }));
      parts.push(
        el(
          "text",
          { x: 8, y: b.top - 6, class: "rt-flat-caption" },
          v === "face" ? "Face-on: looking along −n at the triangle" : "Side view: the triangle's plane edge-on, n up",
        ),
      );
    }

    const extent = Math.max(
      ...[scene.v1, scene.v2, scene.v3, scene.P].map((p) => Math.hypot(...sub(p, F.origin))),
      1e-9,
    );
    const rLen = Math.hypot(...scene.r);
    const rayPoint = (alpha: number): Vec3 => [
      scene.P[0] + scene.r[0] * alpha,
      scene.P[1] + scene.r[1] * alpha,
      scene.P[2] + scene.r[2] * alpha,
    ];
    const reach = (RAY_REACH * extent) / rLen;

    for (const v of views) {
      const b = box(v);
      const g = el("svg", { x: 0, y: b.top, width, height: b.height, viewBox: `0 ${b.top} ${width} ${b.height}` });
      g.setAttribute("overflow", "hidden");
      g.dataset.view = v;
      const px = (p: Vec3) => at(v, p);
      const [p1, p2, p3] = [px(scene.v1), px(scene.v2), px(scene.v3)];
      const centroid = px(F.origin);

      if (!solid) {
        if (v === "face") {
          g.append(
            el("polygon", { points: [p1, p2, p3].map((p) => p.join(",")).join(" "), class: "rt-flat-face" }),
            line(p2, p3, "rt-flat-edge", "triangle"),
            arrow(p1, p2, "e12", "rt-flat-edge"),
            arrow(p1, p3, "e13", "rt-flat-edge"),
            label((p1[0] + p2[0]) / 2, (p1[1] + p2[1]) / 2 + (p3[1] > p1[1] ? -8 : 20), "e", "12", "e12", "middle"),
            label(
              (p1[0] + p3[0]) / 2 + (p2[0] > p1[0] ? -10 : 10),
              (p1[1] + p3[1]) / 2,
              "e",
              "13",
              "e13",
              p2[0] > p1[0] ? "end" : "start",
            ),
          );
          if (!F.degenerate) {
            // n points at the viewer: the usual "arrow tip" symbol, a dot in a circle.
            g.append(
              el("circle", {
                cx: centroid[0],
                cy: centroid[1],
                r: 7,
                class: "rt-flat-n",
                style: `stroke: ${cssVar("n")}`,
              }),
              el("circle", { cx: centroid[0], cy: centroid[1], r: 2, style: `fill: ${cssVar("n")}` }),
              label(centroid[0] + 10, centroid[1] - 8, "n", "", "n"),
            );
          }
        } else {
          const ss = [p1, p2, p3].map((p) => p[0]);
          g.append(
            line([0, centroid[1]], [width, centroid[1]], "rt-flat-plane", "triangle"),
            line([Math.min(...ss), centroid[1]], [Math.max(...ss), centroid[1]], "rt-flat-edgeon", "triangle"),
            el(
              "text",
              // Right of the triangle if there is room, else at the drawing's right edge.
              Math.max(...ss) + 150 < width
                ? { x: Math.max(...ss) + 6, y: centroid[1] + 16, class: "rt-flat-caption" }
                : { x: width - 6, y: centroid[1] + 16, class: "rt-flat-caption", "text-anchor": "end" },
              F.degenerate ? "no plane: the triangle is degenerate" : "plane of the triangle",
            ),
          );
          for (const p of [p1, p2, p3]) g.append(el("circle", { cx: p[0], cy: p[1], r: 3, class: "rt-flat-tick" }));
          if (!F.degenerate) {
            const n = cross(sub(scene.v2, scene.v1), sub(scene.v3, scene.v1));
            const length = normalDisplayLength(n, sub(scene.v2, scene.v1), sub(scene.v3, scene.v1));
            const tip = px([
              F.origin[0] + F.n[0] * length,
              F.origin[1] + F.n[1] * length,
              F.origin[2] + F.n[2] * length,
            ]);
            g.append(arrow(centroid, tip, "n"), label(tip[0] + 8, tip[1] + 4, "n", "", "n"));
          }
        }
      }

      if (mode === "fan" && fan && v === "face") g.append(...fanPaths(fan, fanCurrent, px));

      // The ray p(α) = P + αr: solid ahead of P, dashed behind it; r as an arrow from P.
      const P = px(scene.P);
      const tip = px(handlePosition(scene, "r"));
      if (!distance) {
        g.append(
          line(P, px(rayPoint(reach)), "rt-flat-ray", "r"),
          line(P, px(rayPoint(-reach)), "rt-flat-ray rt-flat-ray--behind", "r"),
          arrow(P, tip, "r", "rt-flat-r"),
          rLabel(P, tip, centroid),
        );
      }
      if (closest && foot) {
        const [q, f] = [px(closest), px(foot)];
        g.append(
          line(P, f, "rt-flat-foot", "n"),
          line(P, q, "rt-flat-closest", "point"),
          el("circle", { cx: q[0], cy: q[1], r: 6, class: "rt-flat-point", style: `fill: ${cssVar("point")}` }),
          label(q[0] + 9, q[1] - 8, "closest", "", "point"),
        );
      }
      if (crossing) {
        const q = px(crossing);
        const inside = x!.status === "inside" && !x!.behind;
        const ring = el("circle", {
          cx: q[0],
          cy: q[1],
          r: 8,
          class: "rt-flat-crossing",
          "data-name": `crossing-${v}`,
          style: `stroke: ${cssVar("point")}; fill: ${inside ? cssVar("point") : "none"}`,
        });
        const opacity = (late ? 0.45 : 1) * (x!.behind ? 0.4 : 1);
        const group = el("g", { opacity, "data-testid": v === "face" ? "flat-crossing" : undefined }, ring);
        // Where p lies under P (r along n), its label goes below, clear of P's.
        const underP = Math.hypot(q[0] - P[0], q[1] - P[1]) < 16;
        group.append(label(q[0] + 9, underP ? q[1] + 22 : q[1] - 9, "p", "", "point"));
        g.append(group);
      }

      // Handles last, on top; P above the tip of r (they overlap when r is along n).
      const order: HandleName[] = v === "face" ? ["r", "v1", "v2", "v3", "P"] : ["v1", "v2", "v3", "r", "P"];
      for (const name of order) {
        if (!names.includes(name)) continue;
        const vertex = name !== "P" && name !== "r";
        if (v === "side" && vertex) continue; // edge-on they overlap: dragged in the face-on view
        const p = px(handlePosition(scene, name));
        const handle = el("circle", {
          cx: p[0],
          cy: p[1],
          r: name === "r" ? HANDLE_PX - 2 : HANDLE_PX,
          class: "rt-flat-handle",
          style: `fill: ${cssVar(HANDLE_COLOR[name])}`,
          "data-handle": name,
          "data-name": `handle-${name}`,
          "data-active": dragging === name ? "" : undefined,
        });
        handle.dataset.testid = `flat-${v}-${name}`;
        g.append(handle);
        if (v === "face") drawn.set(name, handle);
        if (vertex) {
          const i = name.slice(1);
          const [lx, ly] = away(p, centroid, 16);
          g.append(label(lx, ly, "v", i, "triangle", lx < p[0] - 4 ? "end" : lx > p[0] + 4 ? "start" : "middle"));
        } else if (name === "P") {
          const other = distance ? px(foot ?? scene.P) : tip;
          const [lx, ly] = away(P, other, 16);
          g.append(label(lx, ly, "P", "", "P", lx < P[0] - 4 ? "end" : lx > P[0] + 4 ? "start" : "middle"));
        }
      }
      parts.push(g);
    }
    // The crossing at the same horizontal place in both drawings: a thin link between them.
    if (crossing && views.length === 2) {
      const [xf, yf] = facePx(L, toFrame(F, crossing));
      const [, ys] = sidePx(L, toFrame(F, crossing));
      if (xf > 0 && xf < width)
        parts.push(
          line([xf, Math.min(yf, L.face.top + L.face.height)], [xf, Math.max(ys, L.side.top)], "rt-flat-link", "point"),
        );
    }
    svg.replaceChildren(...parts);
    if (solid) note.textContent = "Solid mode: the mesh is drawn only in the 3D view; its crossings are in the panel.";
    else if (F.degenerate) note.textContent = "The triangle is degenerate: drawn in the x–y plane.";
    else note.textContent = "";
    note.hidden = note.textContent === "";
    root.classList.toggle("rt-dragging", dragging !== null);
  });

  const legend = mountFanLegend(root, store, actions);

  const onDown = (event: PointerEvent) => {
    const target = event.target as Element | null;
    const name = target?.getAttribute("data-handle") as HandleName | null;
    const view = target?.closest<SVGElement>("[data-view]")?.dataset.view as View | undefined;
    if (!name || !view || drag || event.button > 0) return;
    event.preventDefault();
    if (!actions.startDrag(name).ok) return; // locked: the notice says why
    svg.setPointerCapture(event.pointerId);
    drag = {
      name,
      view,
      pointerId: event.pointerId,
      x: event.clientX,
      y: event.clientY,
      start: handlePosition(store.scene.peek(), name),
    };
  };
  const onMove = (event: PointerEvent) => {
    if (!drag || event.pointerId !== drag.pointerId || !frame || !layout) return;
    const position = draggedTo(frame, layout, drag.view, drag.start, event.clientX - drag.x, event.clientY - drag.y);
    const scene = store.scene.peek();
    actions.setHandle(drag.name, draggedValue(scene, drag.name, position, snapStep(1 / layout.k)), "user", false);
  };
  const onUp = (event: PointerEvent) => {
    if (!drag || event.pointerId !== drag.pointerId) return;
    drag = null;
    actions.endDrag();
  };
  const onKey = (event: KeyboardEvent) => {
    if (event.key !== "Escape" || !drag) return;
    drag = null;
    actions.cancelDrag();
  };
  svg.addEventListener("pointerdown", onDown);
  svg.addEventListener("pointermove", onMove);
  svg.addEventListener("pointerup", onUp);
  svg.addEventListener("pointercancel", onUp);
  window.addEventListener("keydown", onKey);

  const quality: Quality = { renderer: "", software: true, antialias: false, restRatio: 1, movingRatio: 1 };
  const still = { position: [0, 0, 1] as Vec3, target: [0, 0, 0] as Vec3 };

  return {
    kind: "flat",
    quality,
    screenPosition(name) {
      const handle = drawn.get(name);
      if (!handle) return null;
      const r = handle.getBoundingClientRect();
      return { x: r.left + r.width / 2, y: r.top + r.height / 2 };
    },
    viewDirection: () => {
      const n = frame?.n ?? [0, 0, 1];
      return [-n[0], -n[1], -n[2]];
    },
    setCamera() {},
    cameraState: () => still,
    setFocus(names) {
      root.dataset.focus = names.join(" ");
    },
    showAnswer(visible) {
      answerShown.value = visible;
    },
    capture: () => null,
    voxelCount: () => 0,
    voxelTriangles: () => 0,
    waitingGroups: () => 0,
    solidDrawnFaces: () => 0,
    distanceRegion: () => null,
    drawnColor(name) {
      const node = svg.querySelector(`[data-name="${CSS.escape(name)}"]`);
      if (!node) return null;
      const style = getComputedStyle(node);
      return hexOf(style.fill !== "none" ? style.fill : style.stroke);
    },
    dispose() {
      stop();
      legend();
      observer.disconnect();
      svg.removeEventListener("pointerdown", onDown);
      svg.removeEventListener("pointermove", onMove);
      svg.removeEventListener("pointerup", onUp);
      svg.removeEventListener("pointercancel", onUp);
      window.removeEventListener("keydown", onKey);
      root.remove();
    },
  };
}
