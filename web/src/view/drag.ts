// A drag controller for the handles, in the manner of three.js's DragControls: it owns its
// raycaster and plane, follows the pointer (mouse, touch, pen) and reports drag start / move /
// end / cancel; it never writes the scene (view/index.ts turns its events into actions).
// Anything but a handle is left to OrbitControls. Modes while dragging:
//   plain      in the plane through the handle facing the camera (the handle stays under the pointer)
//   Shift/Alt  along the view direction (depth), driven by vertical pointer motion
//   X / Y / Z  along that world axis through the drag's start (press again to release)
//   Escape     cancels the drag, putting the handle back
// Its keys are registered in the page's one shortcut registry, active only while dragging.
import { Plane, Raycaster, Vector2, Vector3 } from "three";
import { addShortcut } from "../inputs/shortcuts";
import type { HandleName, Vec3 } from "../state/scene";
import type { DragGuide } from "./guide";
import type { HandlesView } from "./handles";
import { closestOnLineToRay, snapStep } from "./math";
import type { Stage } from "./stage";

type Mode = "plane" | "depth" | "axis";
type Axis = 0 | 1 | 2;

const AXIS_KEYS: Record<string, Axis> = { x: 0, y: 1, z: 2 };
/** World units of depth per pixel of vertical motion, relative to one pixel at the handle. */
const DEPTH_GAIN = 1.5;

export interface DragEvents {
  /** A drag of `name` may begin; false refuses it (a locked handle): the pointer does nothing. */
  onStart(name: HandleName): boolean;
  /** The handle is dragged to `position`; `step` is a rounding finer than one pixel there. */
  onMove(name: HandleName, position: Vec3, step: number): void;
  onEnd(name: HandleName): void;
  /** Escape: the handle goes back to where the drag began. */
  onCancel(name: HandleName): void;
  /** The handle under a hovering mouse or pen changed (null: none). */
  onHover(name: HandleName | null): void;
  /** Whether a handle is fixed (by the embedding page): it shows a "not allowed" cursor. */
  isLocked?(name: HandleName): boolean;
  /** A finger came down on a handle (its name) or on the background (null). */
  onTouchPick?(name: HandleName | null): void;
  /** Whether a touch drag moves along the world z axis only (the view's depth toggle). */
  touchDepth?(): boolean;
}

export interface DragOptions extends DragEvents {
  stage: Stage;
  handles: HandlesView;
  guide: DragGuide;
}

interface ActiveDrag {
  pointerId: number;
  name: HandleName;
  /** The handle's position at pointerdown. */
  start: Vector3;
  /** The pointer ray's origin and direction at pointerdown (for the axis mode's grab offset). */
  startRayOrigin: Vector3;
  startRayDir: Vector3;
  rect: DOMRect;
  mode: Mode;
  axis: Axis | null;
  /** Where the current mode began: handle position, pointer position. */
  base: Vector3;
  baseY: number;
  /** Plane mode: handle minus the pointer's hit on the plane, so the grab point stays put. */
  offset: Vector3;
  /** Depth mode: world units per pixel at the handle. Also sets the rounding step. */
  worldPerPixel: number;
  /** Axis mode: the axis parameter of the pointer at drag start. */
  axisGrab: number;
  lastX: number;
  lastY: number;
}

export function attachDrag(options: DragOptions): () => void {
  const { stage, handles, guide, onHover } = options;
  const root = stage.root;
  const raycaster = new Raycaster();
  const ndc = new Vector2();
  const plane = new Plane();
  const viewDir = new Vector3();
  const hit = new Vector3();
  const next = new Vector3();
  const axisDir: [number, number, number] = [0, 0, 0];
  const lineOrigin: [number, number, number] = [0, 0, 0];
  const rayOrigin: [number, number, number] = [0, 0, 0];
  const rayDir: [number, number, number] = [0, 0, 0];
  const position: [number, number, number] = [0, 0, 0];
  let drag: ActiveDrag | null = null;
  let hovered: HandleName | null = null;

  const pick = (event: PointerEvent): HandleName | null =>
    handles.pick(stage, event.clientX, event.clientY, event.pointerType);

  function setHover(name: HandleName | null): void {
    if (name === hovered) return;
    hovered = name;
    root.style.cursor = name ? (options.isLocked?.(name) ? "not-allowed" : "grab") : "";
    onHover(name);
  }

  function pointerRay(d: ActiveDrag | null, clientX: number, clientY: number): void {
    const rect = d?.rect ?? stage.canvas.getBoundingClientRect();
    ndc.set(((clientX - rect.left) / rect.width) * 2 - 1, -((clientY - rect.top) / rect.height) * 2 + 1);
    raycaster.setFromCamera(ndc, stage.camera);
  }

  /** Start the current mode from where the handle and the pointer are now (no jump on a switch). */
  function rebase(d: ActiveDrag): void {
    d.base.copy(handles.position(d.name));
    d.baseY = d.lastY;
    d.worldPerPixel = stage.worldPerPixelAt(d.base);
    stage.camera.getWorldDirection(viewDir);
    if (d.mode === "plane") {
      pointerRay(d, d.lastX, d.lastY);
      plane.setFromNormalAndCoplanarPoint(viewDir, d.base);
      if (raycaster.ray.intersectPlane(plane, hit)) d.offset.subVectors(d.base, hit);
      else d.offset.set(0, 0, 0);
    } else if (d.mode === "axis" && d.axis !== null) {
      axisDir[0] = axisDir[1] = axisDir[2] = 0;
      axisDir[d.axis] = 1;
      d.start.toArray(lineOrigin);
      d.startRayOrigin.toArray(rayOrigin);
      d.startRayDir.toArray(rayDir);
      d.axisGrab = closestOnLineToRay(lineOrigin, axisDir, rayOrigin, rayDir) ?? 0;
    }
    guide.showAxis(d.mode === "axis" ? d.axis : null, d.start);
    root.dataset.dragMode = d.mode === "axis" ? `axis-${"xyz"[d.axis ?? 0]}` : d.mode;
  }

  function setMode(d: ActiveDrag, mode: Mode, axis: Axis | null): void {
    if (mode === d.mode && axis === d.axis) return;
    d.mode = mode;
    d.axis = axis;
    rebase(d);
  }

  /** Move the dragged handle for the pointer at (clientX, clientY). */
  function follow(d: ActiveDrag): void {
    pointerRay(d, d.lastX, d.lastY);
    if (d.mode === "plane") {
      stage.camera.getWorldDirection(viewDir);
      plane.setFromNormalAndCoplanarPoint(viewDir, d.base);
      if (!raycaster.ray.intersectPlane(plane, hit)) return;
      next.addVectors(hit, d.offset);
    } else if (d.mode === "depth") {
      stage.camera.getWorldDirection(viewDir);
      next.copy(d.base).addScaledVector(viewDir, (d.baseY - d.lastY) * d.worldPerPixel * DEPTH_GAIN);
    } else {
      raycaster.ray.origin.toArray(rayOrigin);
      raycaster.ray.direction.toArray(rayDir);
      const t = closestOnLineToRay(lineOrigin, axisDir, rayOrigin, rayDir);
      if (t === null) return; // looking straight down the axis: stay put
      next.copy(d.start).setComponent(d.axis ?? 0, d.start.getComponent(d.axis ?? 0) + (t - d.axisGrab));
    }
    next.toArray(position);
    options.onMove(d.name, [position[0], position[1], position[2]], snapStep(d.worldPerPixel));
    guide.showDrop(handles.position(d.name));
    stage.requestRender();
  }

  function modifierMode(d: ActiveDrag, shift: boolean): void {
    if (d.mode === "axis") return; // an axis constraint wins over Shift
    setMode(d, shift ? "depth" : "plane", null);
  }

  function onPointerDown(event: PointerEvent): void {
    if (drag) {
      // A second finger or button during a drag: neither orbit nor start another drag.
      event.stopPropagation();
      event.preventDefault();
      return;
    }
    if (event.pointerType === "mouse" && event.button !== 0) return;
    if ((event.target as Element | null)?.closest?.("button")) return; // the view's own buttons
    const name = pick(event);
    if (event.pointerType === "touch") options.onTouchPick?.(name);
    if (!name) return; // the background: OrbitControls orbits, zooms and pans
    event.stopPropagation(); // capture phase on the root: the canvas (OrbitControls) never sees it
    event.preventDefault();
    if (!options.onStart(name)) return; // refused (locked; onStart says so): neither a drag nor an orbit
    const start = handles.position(name).clone();
    const zOnly = event.pointerType === "touch" && options.touchDepth?.() === true;
    pointerRay(null, event.clientX, event.clientY);
    drag = {
      pointerId: event.pointerId,
      name,
      start,
      startRayOrigin: raycaster.ray.origin.clone(),
      startRayDir: raycaster.ray.direction.clone(),
      rect: stage.canvas.getBoundingClientRect(),
      mode: zOnly ? "axis" : event.shiftKey || event.altKey ? "depth" : "plane",
      axis: zOnly ? 2 : null,
      base: start.clone(),
      baseY: event.clientY,
      offset: new Vector3(),
      worldPerPixel: 1,
      axisGrab: 0,
      lastX: event.clientX,
      lastY: event.clientY,
    };
    root.setPointerCapture(event.pointerId);
    stage.controls.enabled = false;
    setHover(name);
    root.style.cursor = "grabbing";
    root.classList.add("rt-dragging");
    rebase(drag);
    guide.showDrop(start);
    stage.requestRender();
  }

  function onPointerMove(event: PointerEvent): void {
    if (drag) {
      if (event.pointerId !== drag.pointerId) return;
      drag.lastX = event.clientX;
      drag.lastY = event.clientY;
      modifierMode(drag, event.shiftKey || event.altKey);
      follow(drag);
      return;
    }
    if (event.pointerType === "touch" || event.buttons !== 0) return; // orbiting, or no hover on touch
    setHover(pick(event));
  }

  function end(event?: PointerEvent): void {
    const d = drag;
    if (!d || (event && event.pointerId !== d.pointerId)) return;
    drag = null;
    if (root.hasPointerCapture(d.pointerId)) root.releasePointerCapture(d.pointerId);
    stage.controls.enabled = true;
    root.classList.remove("rt-dragging");
    delete root.dataset.dragMode;
    guide.showAxis(null);
    guide.showDrop(null);
    options.onEnd(d.name);
    // After a touch drag nothing hovers; after a mouse drag the handle is still under the pointer.
    if (event?.pointerType === "touch") setHover(null);
    else root.style.cursor = hovered ? "grab" : "";
    stage.requestRender();
  }

  const whileDragging = () => drag !== null;
  const removeKeys = [
    addShortcut({
      keys: ["Escape"],
      description: "While dragging: cancel (the handle goes back)",
      when: whileDragging,
      run: () => {
        const d = drag!;
        options.onCancel(d.name);
        end();
      },
    }),
    addShortcut({
      keys: ["x", "y", "z"],
      description: "While dragging: move along that axis (again: release)",
      when: whileDragging,
      modifiers: "any",
      run: (event) => {
        if (event.repeat) return;
        const d = drag!;
        const axis = AXIS_KEYS[event.key.toLowerCase()]!;
        if (d.axis === axis) setMode(d, event.shiftKey || event.altKey ? "depth" : "plane", null);
        else setMode(d, "axis", axis);
        follow(d);
      },
    }),
    addShortcut({
      keys: ["Shift", "Alt"],
      description: "While dragging: move in depth",
      when: whileDragging,
      modifiers: "any",
      keyup: true,
      // preventDefault (by the registry): Alt alone would focus the browser's menu bar.
      run: (event) => modifierMode(drag!, event.shiftKey || event.altKey),
    }),
  ];

  function onLeave(event: PointerEvent): void {
    if (!drag && event.pointerType !== "touch") setHover(null);
  }

  const cancel = (event: PointerEvent): void => end(event);
  root.addEventListener("pointerdown", onPointerDown, { capture: true });
  root.addEventListener("pointermove", onPointerMove);
  root.addEventListener("pointerup", cancel);
  root.addEventListener("pointercancel", cancel);
  root.addEventListener("lostpointercapture", cancel);
  root.addEventListener("pointerleave", onLeave);

  return () => {
    end();
    root.removeEventListener("pointerdown", onPointerDown, { capture: true });
    root.removeEventListener("pointermove", onPointerMove);
    root.removeEventListener("pointerup", cancel);
    root.removeEventListener("pointercancel", cancel);
    root.removeEventListener("lostpointercapture", cancel);
    root.removeEventListener("pointerleave", onLeave);
    for (const remove of removeKeys) remove();
  };
}
