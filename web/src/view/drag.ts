// Pointer handling (mouse, touch, pen): dragging a handle writes the store's scene through
// moveHandle; anything else is left to OrbitControls. Modes while dragging:
//   plain      in the plane through the handle facing the camera (the handle stays under the pointer)
//   Shift/Alt  along the view direction (depth), driven by vertical pointer motion
//   X / Y / Z  along that world axis through the drag's start (press again to release)
//   Escape     cancels the drag, putting the handle back
import { Plane, Raycaster, Vector2, Vector3 } from "three";
import type { HandleName, Scene, Vec3 } from "../state/scene";
import { isLocked } from "../state/lock";
import type { Store } from "../state/store";
import type { DragGuide } from "./guide";
import type { HandlesView } from "./handles";
import { closestOnLineToRay, snappedMove, snapStep } from "./math";
import type { Stage } from "./stage";

type Mode = "plane" | "depth" | "axis";
type Axis = 0 | 1 | 2;

const AXIS_KEYS: Record<string, Axis> = { x: 0, y: 1, z: 2 };
/** World units of depth per pixel of vertical motion, relative to one pixel at the handle. */
const DEPTH_GAIN = 1.5;

export interface DragOptions {
  stage: Stage;
  store: Store;
  handles: HandlesView;
  guide: DragGuide;
  /** The handle under a hovering mouse or pen changed (null: none). */
  onHover(name: HandleName | null): void;
}

interface ActiveDrag {
  pointerId: number;
  name: HandleName;
  startScene: Scene;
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
  const { stage, store, handles, guide, onHover } = options;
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

  /** The handle under the pointer, unless it is locked (then the pointer orbits as on the background). */
  function pick(event: PointerEvent): HandleName | null {
    const name = handles.pick(stage, event.clientX, event.clientY, event.pointerType);
    return name && !isLocked(store.settings.peek(), name) ? name : null;
  }

  function setHover(name: HandleName | null): void {
    if (name === hovered) return;
    hovered = name;
    root.style.cursor = name ? "grab" : "";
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
    const scene = store.scene.peek();
    const moved = snappedMove(scene, d.name, position as Vec3, snapStep(d.worldPerPixel));
    if (moved !== scene) store.scene.value = moved;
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
    const name = pick(event);
    if (!name) return; // the background: OrbitControls orbits, zooms and pans
    event.stopPropagation(); // capture phase on the root: the canvas (OrbitControls) never sees it
    event.preventDefault();
    const start = handles.position(name).clone();
    pointerRay(null, event.clientX, event.clientY);
    drag = {
      pointerId: event.pointerId,
      name,
      startScene: store.scene.peek(),
      start,
      startRayOrigin: raycaster.ray.origin.clone(),
      startRayDir: raycaster.ray.direction.clone(),
      rect: stage.canvas.getBoundingClientRect(),
      mode: event.shiftKey || event.altKey ? "depth" : "plane",
      axis: null,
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
    store.dragging.value = name;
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
    store.dragging.value = null;
    // After a touch drag nothing hovers; after a mouse drag the handle is still under the pointer.
    if (event?.pointerType === "touch") setHover(null);
    else root.style.cursor = hovered ? "grab" : "";
    stage.requestRender();
  }

  function onKey(event: KeyboardEvent): void {
    const d = drag;
    if (!d) return;
    const key = event.key.toLowerCase();
    if (event.type === "keydown" && key === "escape") {
      event.preventDefault();
      store.scene.value = { ...store.scene.peek(), [d.name]: d.startScene[d.name] };
      end();
      return;
    }
    if (event.type === "keydown" && key in AXIS_KEYS && !event.repeat) {
      event.preventDefault();
      const axis = AXIS_KEYS[key]!;
      if (d.axis === axis) setMode(d, event.shiftKey || event.altKey ? "depth" : "plane", null);
      else setMode(d, "axis", axis);
      follow(d);
      return;
    }
    if (key === "shift" || key === "alt") {
      event.preventDefault(); // Alt alone would focus the browser's menu bar
      modifierMode(d, event.shiftKey || event.altKey);
    }
  }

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
  window.addEventListener("keydown", onKey);
  window.addEventListener("keyup", onKey);

  return () => {
    end();
    root.removeEventListener("pointerdown", onPointerDown, { capture: true });
    root.removeEventListener("pointermove", onPointerMove);
    root.removeEventListener("pointerup", cancel);
    root.removeEventListener("pointercancel", cancel);
    root.removeEventListener("lostpointercapture", cancel);
    root.removeEventListener("pointerleave", onLeave);
    window.removeEventListener("keydown", onKey);
    window.removeEventListener("keyup", onKey);
  };
}
