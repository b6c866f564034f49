// Labels that never collide: after every view has placed its labels (view/labels.ts), one pass in
// screen space puts each label's box just outside the thing it names (a handle's sphere, the
// crossing's ring: never half behind it) on the side its view chose, and nudges it round its
// anchor, then further out, until it overlaps no label placed before it and no handle. Labels
// are placed in priority order (the vertices and P first); one that finds no free place keeps the
// least crowded, and a minor one (an axis tick's number) is hidden instead.
// The work per frame is constant (a few dozen labels), with label sizes measured once per text.
import { Vector2, Vector3, type Object3D } from "three";
import type { CSS2DObject } from "three/addons/renderers/CSS2DRenderer.js";
import type { Stage } from "./stage";

export interface Circle {
  x: number;
  y: number;
  r: number;
}

export interface Box {
  left: number;
  top: number;
  right: number;
  bottom: number;
}

export interface LabelEntry {
  label: CSS2DObject;
  /** The world point the label names; read at every layout. */
  anchor: Vector3;
  /** The box's gap from the anchor on screen, in CSS pixels (a handle's radius and a margin). */
  clear: () => number;
  /** A preferred screen direction (x right, y down); else the side the view put the label on. */
  direction?: readonly [number, number];
  /** The label sits at its anchor (axis letters, tick numbers) unless that is taken. */
  atAnchor?: boolean;
  /** Hidden rather than moved when its place is taken. */
  minor?: boolean;
}

/** Space kept between two label boxes, and between a box and a handle. */
const PAD_PX = 2;
/** A minor label keeps farther from a handle: a tick's number beside v2 would read as v2's. */
const MINOR_PAD_PX = 14;
/** Turns tried round the anchor, from the preferred side (degrees). */
const TURNS = [0, 40, -40, 80, -80, 120, -120, 160, -160, 180];
/** Extra distance tried when no turn is free. */
const FARTHER = [0, 10, 24];

const overlapArea = (a: Box, b: Box): number =>
  Math.max(0, Math.min(a.right, b.right) - Math.max(a.left, b.left) + PAD_PX) *
  Math.max(0, Math.min(a.bottom, b.bottom) - Math.max(a.top, b.top) + PAD_PX);

/** How deep a circle reaches into a box (0: clear of it, with the padding). */
function circleIntrusion(box: Box, c: Circle, pad: number): number {
  const dx = Math.max(box.left - c.x, 0, c.x - box.right);
  const dy = Math.max(box.top - c.y, 0, c.y - box.bottom);
  return Math.max(0, c.r + pad - Math.hypot(dx, dy));
}

function shownInScene(object: Object3D): boolean {
  for (let o: Object3D | null = object; o; o = o.parent) if (!o.visible) return false;
  return true;
}

export class LabelLayout {
  private readonly entries: LabelEntry[] = [];
  private readonly sizes = new WeakMap<HTMLElement, { key: string; w: number; h: number }>();
  private readonly a = new Vector2();
  private readonly b = new Vector2();
  private readonly view = new Vector3();
  private circles: () => Circle[] = () => [];
  private more: () => readonly LabelEntry[] = () => [];

  /** Adds labels in priority order: the first added is placed first. */
  add(...entries: LabelEntry[]): void {
    for (const entry of entries) entry.label.center.set(0.5, 0.5);
    this.entries.push(...entries);
  }

  /** Where the handles and other round things are on screen (canvas CSS pixels), for every layout. */
  setObstacles(circles: () => Circle[]): void {
    this.circles = circles;
  }

  /** Labels that come and go (the axes' tick numbers), placed after the others. */
  setMore(more: () => readonly LabelEntry[]): void {
    this.more = more;
  }

  private size(element: HTMLElement, root: HTMLElement): { w: number; h: number } {
    const key = `${root.dataset.focus ?? ""}|${document.documentElement.dataset.present ?? ""}|${element.textContent}`;
    const cached = this.sizes.get(element);
    if (cached && cached.key === key) return cached;
    const w = element.offsetWidth;
    const h = element.offsetHeight;
    // Not laid out yet (hidden last frame): an estimate, measured again next time.
    if (w === 0 || h === 0) return { w: 10 * (element.textContent?.length ?? 1) + 4, h: 18 };
    const size = { key, w, h };
    this.sizes.set(element, size);
    return size;
  }

  layout(stage: Stage): void {
    const { width, height } = stage.size;
    const obstacles = this.circles();
    const placed: Box[] = [];
    for (const entry of [...this.entries, ...this.more()]) {
      const { label } = entry;
      label.center.set(0.5, 0.5);
      label.layers.set(0);
      if (!shownInScene(label)) continue;
      // Behind the camera: CSS2DRenderer hides it anyway.
      this.view.copy(entry.anchor).applyMatrix4(stage.camera.matrixWorldInverse);
      if (this.view.z >= -stage.camera.near) continue;
      const { w, h } = this.size(label.element, stage.root);
      stage.toScreen(entry.anchor, this.a);
      const ax = this.a.x;
      const ay = this.a.y;
      let dx = 0;
      let dy = -1;
      if (entry.direction) [dx, dy] = entry.direction;
      else if (!entry.atAnchor) {
        stage.toScreen(label.position, this.b);
        dx = this.b.x - ax;
        dy = this.b.y - ay;
      }
      const len = Math.hypot(dx, dy);
      if (len > 0.5 && Number.isFinite(len)) [dx, dy] = [dx / len, dy / len];
      else [dx, dy] = [0, -1];
      const clear = entry.clear();
      let best: { box: Box; cost: number; x: number; y: number } | null = null;
      const tryAt = (x: number, y: number): boolean => {
        const box = { left: x - w / 2, top: y - h / 2, right: x + w / 2, bottom: y + h / 2 };
        let cost = 0;
        for (const other of placed) cost += overlapArea(box, other);
        for (const c of obstacles) cost += circleIntrusion(box, c, entry.minor ? MINOR_PAD_PX : PAD_PX) * (w + h);
        const outside =
          Math.max(0, -box.left) +
          Math.max(0, box.right - width) +
          Math.max(0, -box.top) +
          Math.max(0, box.bottom - height);
        cost += outside * 0.5 * (w + h);
        if (!best || cost < best.cost) best = { box, cost, x, y };
        return cost === 0;
      };
      let free = entry.atAnchor ? tryAt(ax, ay) : false;
      for (const extra of FARTHER) {
        if (free || (entry.minor && entry.atAnchor)) break;
        for (const turn of TURNS) {
          const t = (turn * Math.PI) / 180;
          const ux = dx * Math.cos(t) - dy * Math.sin(t);
          const uy = dx * Math.sin(t) + dy * Math.cos(t);
          // From the anchor to the box's edge along (ux, uy): the gap, then half the box that way.
          const reach = clear + extra + (Math.abs(ux) * w + Math.abs(uy) * h) / 2;
          if ((free = tryAt(ax + ux * reach, ay + uy * reach))) break;
        }
      }
      const chosen = best as { box: Box; cost: number; x: number; y: number } | null;
      if (!chosen) continue;
      if (!free && entry.minor) {
        label.layers.set(1); // the camera sees layer 0 only: CSS2DRenderer hides it
        continue;
      }
      placed.push(chosen.box);
      stage.offsetOnScreen(entry.anchor, chosen.x - ax, chosen.y - ay, label.position);
    }
  }
}
