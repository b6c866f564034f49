// mountView: the three.js view of the triangle, the ray and the crossing point. It only reads
// the store (scene, result, dragging) and redraws; the drag controller's events become actions.
import "./view.css";
import { effect, signal } from "@preact/signals-core";
import { Vector3, type Color } from "three";
import { HANDLE_NAMES, handlePosition, type HandleName, type Scene, type Vec3 } from "../state/scene";
import type { Actions } from "../state/actions";
import type { Store } from "../state/store";
import { CrossingView } from "./crossing";
import { attachDrag } from "./drag";
import { createGrid } from "./grid";
import { DragGuide } from "./guide";
import { HandlesView } from "./handles";
import { createHint, createLockHint } from "./hint";
import { isLocked } from "../state/lock";
import { boundingSphere, draggedValue, fitDistance, frameBox, sub } from "./math";
import { NormalView } from "./normal";
import { RayView } from "./ray";
import type { Quality } from "./quality";
import { createStage } from "./stage";
import { DistanceView } from "./distance";
import { RegionsView } from "./regions";
import { TriangleView } from "./triangle";
import { applyLook, type ViewLook } from "./theme";
import type { ReadonlySignal } from "@preact/signals-core";
import { FanView } from "./fan";
import { mountFanLegend } from "./fan-legend";
import { drawFaceLimit } from "./simplify-math";
import { SolidView } from "./solid";
import { ALL_CELLS_UP_TO, ALL_CELLS_UP_TO_SOFTWARE } from "../state/solid";
import { ConstructionView, type BuiltArrow } from "./construction";
import { AxesView } from "./axes";
import { PlaneView, type PlaneGeometry } from "./plane";
import { LabelLayout } from "./label-layout";
import { createDepthToggle } from "./depth-toggle";
import { stageDrawing } from "./staged-drawing";

export interface ViewHandle {
  /** "3d": three.js; "flat": the SVG drawing shown where WebGL is missing (view/flat). */
  readonly kind: "3d" | "flat";
  /** A handle's centre in viewport CSS pixels (clientX/clientY space), null if behind the camera. */
  screenPosition(name: HandleName): { x: number; y: number } | null;
  /** The camera's unit look direction in world coordinates. */
  viewDirection(): Vec3;
  setCamera(position: Vec3, target: Vec3): void;
  /** Where the camera is and what it looks at (for a smooth camera move). */
  cameraState(): { position: Vec3; target: Vec3 };
  /** Emphasise the labels of these quantities (walkthrough: "v1", "e12", "n", "r", "P", "p", …). */
  setFocus(names: readonly string[]): void;
  /** Hide the crossing point (exercise mode: predict before you see it). */
  showAnswer(visible: boolean): void;
  /** Renders now and returns the WebGL canvas (readable in this task) and the label layer; null without one. */
  capture(): { canvas: HTMLCanvasElement; root: HTMLElement } | null;
  /** How finely this machine draws (software renderers draw coarser while something moves). */
  readonly quality: Quality;
  /** Distance mode: the region of the plane drawn stronger (Python's "face", "e12", …, "v3"), or null. */
  distanceRegion(): string | null;
  /** Solid mode: how many voxels are drawn (whole or by their faces). */
  voxelCount(): number;
  /** Triangles the voxels cost (12 a box, 2 a face of a shell). */
  voxelTriangles(): number;
  /** Groups of the scene not drawn yet: the first frame draws the handles only. */
  waitingGroups(): number;
  /** Solid mode: how many of the mesh's faces are drawn (a simplified copy stands in for a big mesh). */
  solidDrawnFaces(): number;
  /** Walkthrough: build p = v1 + u e12 + v e13 as arrows (the barycentric step). */
  showConstruction?(shown: boolean): void;
  /** The construction's arrows as drawn now (empty while hidden); a test hook. */
  construction?(): BuiltArrow[];
  /** What is drawn of the plane, the drop lines and the ray, in world space (3D view only). */
  planeGeometry?(): ViewGeometry;
  /** The colour (#rrggbb) the named object ("grid-major", "guide-drop", "handle-P", …) was last drawn in. */
  drawnColor(name: string): string | null;
  dispose(): void;
}

export interface ViewGeometry extends PlaneGeometry {
  /** Whether the plane is drawn at all (not for a degenerate triangle, nor in solid mode). */
  planeShown: boolean;
  /** The ray's visible segments: "ray-forward" (P to the crossing, or on), "ray-after", "ray-backward". */
  ray: { name: string; from: Vec3; to: Vec3 }[];
}

/** The 3/4 view from above, in front and to the right, used at start and by "Reset view". */
const VIEW_FROM: Vec3 = [1, -1.9, 0.95];
const FRAME_TWEEN_MS = 450;

export interface ViewOptions {
  /** The theme's colours and presenter mode's thicker lines (default: light, scale 1). */
  look?: ReadonlySignal<ViewLook>;
}

export function mountView(
  container: HTMLElement,
  store: Store,
  actions: Actions,
  options: ViewOptions = {},
): ViewHandle {
  if (getComputedStyle(container).position === "static") container.style.position = "relative";
  const stage = createStage(container);
  const triangle = new TriangleView();
  const ray = new RayView();
  const normal = new NormalView();
  const crossing = new CrossingView();
  const handles = new HandlesView();
  const guide = new DragGuide();
  const distance = new DistanceView();
  const regions = new RegionsView();
  const fan = new FanView();
  const plane = new PlaneView();
  const axes = new AxesView();
  stage.scene.add(plane.group, axes.group);
  stage.scene.add(fan.group);
  const grid = createGrid();
  stage.scene.add(grid, triangle.group, normal.group, ray.group, crossing.group, handles.group, guide.group);
  stage.scene.add(distance.group, regions.group);
  const solid = new SolidView({
    faceLimit: drawFaceLimit(stage.quality.software),
    cellLimit: stage.quality.software ? ALL_CELLS_UP_TO_SOFTWARE : ALL_CELLS_UP_TO,
    noteRoot: stage.root,
    redraw: () => stage.requestRender(),
  });
  stage.scene.add(solid.group);
  const construction = new ConstructionView();
  stage.scene.add(construction.group);
  // The first frame: the handles, which a drag needs; the rest follows in two idle moments.
  // Each is a full frame more, which a software renderer draws and reads back on the CPU, so
  // there are few; groups hidden at first (the crossing, the regions, the guide) wait for
  // nothing.
  const staged = stageDrawing(stage, [
    [triangle.group, ray.group],
    [grid, axes.group, plane.group, normal.group],
  ]);
  const answerShown = signal(true);

  // The plane's patch and the axes are rebuilt once per frame, not per pointer move: a drag
  // storm sends many scenes between two frames.
  let planeScene: Scene | null = null;
  const flushPlane = (): void => {
    if (!planeScene) return;
    plane.update(planeScene);
    axes.update(planeScene);
    planeScene = null;
  };
  const removePlane = stage.onLayout(flushPlane);
  const removeLayout = stage.onLayout((s) => {
    triangle.layout(s);
    ray.layout(s);
    normal.layout(s);
    crossing.layout(s);
    handles.layout(s);
    solid.layout(s);
    construction.layout(s);
    axes.layout(s);
  });

  const theme = options.look;
  const removeLook = theme ? stage.onLayout(() => applyLook(stage, theme.peek(), [fan])) : () => {};
  // After the views and the look (handle sizes): labels in priority order, clear of each other.
  const labels = new LabelLayout();
  const radius = (name: HandleName) => handles.radiusPx(stage, name);
  const [v1Label, v2Label, v3Label, e12Label, e13Label] = triangle.labelEntries(radius);
  const [pLabel, rLabel] = ray.labelEntries(radius);
  labels.add(v1Label!, v2Label!, v3Label!, pLabel!, ...crossing.labelEntries(), ...distance.labelEntries());
  labels.add(...normal.labelEntries(), rLabel!, e12Label!, e13Label!, ...axes.letterEntries());
  labels.setMore(() => axes.tickLabels());
  labels.setObstacles(() => {
    const circles = handles.circles(stage);
    const ring = crossing.ringOnScreen(stage);
    return ring ? [...circles, ring] : circles;
  });
  const removeLabels = stage.onLayout(() => labels.layout(stage));

  const hovered = signal<HandleName | null>(null);
  let drawnSolid: unknown[] = [];
  const lockHint = createLockHint(stage.root);
  let framedMesh: unknown = null;
  const disposers = [
    effect(() => {
      const scene = store.scene.value;
      triangle.update(scene);
      ray.update(scene);
      normal.update(scene);
      handles.update(scene);
      planeScene = scene;
      stage.requestRender();
    }),
    effect(() => {
      crossing.update(store.result.value, store.late.value);
      // Distance mode: the ray is r = n̂ (drawn from Python's foot), not the scene's r.
      const distanceMode = store.settings.value.mode === "distance";
      distance.update(store.result.value, distanceMode && answerShown.value);
      regions.update(store.result.value, distanceMode && answerShown.value);
      ray.showDirection(!distanceMode);
      handles.setShown("r", !distanceMode);
      const solidMode = store.settings.value.mode === "solid";
      if (distanceMode || solidMode || !answerShown.value) crossing.group.visible = false;
      // The ray beyond the plane, the crossing's drop line and the tinted outside half-planes
      // would each give the answer away: only with the crossing shown.
      const result = store.result.value;
      const shown = crossing.group.visible && result?.ok ? result.intersect : null;
      ray.setCrossing(shown && !shown.behind ? shown.alpha : null);
      plane.setCrossing(shown?.point ?? null);
      plane.setTinted(store.settings.value.mode === "ray" && answerShown.value);
      stage.requestRender();
    }),
    effect(() => {
      construction.update(store.result.value);
      stage.requestRender();
    }),
    effect(() => {
      fan.update(store.fan.value, store.fanCurrent.value);
      stage.requestRender();
    }),
    mountFanLegend(stage.root, store, actions),
    // Solid mode: the mesh replaces the triangle; P and r stay draggable.
    effect(() => {
      const solidMode = store.settings.value.mode === "solid";
      const { mesh, crossings: answer, voxels, voxelSlice, closest, naive } = store.solid.value;
      // A progress note or a status changes nothing drawn: no frame (a frame at rest is dear).
      const drawn = [solidMode, mesh, answer, voxels, voxelSlice, closest, naive];
      if (drawnSolid.length && drawn.every((x, i) => x === drawnSolid[i])) return;
      drawnSolid = drawn;
      solid.setShown(solidMode);
      for (const group of [triangle.group, normal.group, plane.group]) group.visible = !solidMode;
      for (const name of ["v1", "v2", "v3"] as const) handles.setShown(name, !solidMode);
      solid.setMesh(mesh);
      solid.setCrossings(solidMode ? answer : null, naive);
      solid.setVoxels(voxels, voxelSlice);
      solid.setClosest(solidMode ? closest : null);
      stage.requestRender();
    }),
    // A new mesh is framed whole, with P.
    effect(() => {
      const mesh = store.solid.value.mesh;
      if (store.settings.value.mode !== "solid" || !mesh || mesh === framedMesh) return;
      framedMesh = mesh;
      const [lo, hi] = mesh.bounds;
      const { center, radius } = boundingSphere([lo, hi, store.scene.peek().P]);
      const distance = fitDistance(radius, stage.camera.fov, stage.camera.aspect, 1.1);
      const dir = new Vector3(...VIEW_FROM).normalize();
      setCamera([center[0] + dir.x * distance, center[1] + dir.y * distance, center[2] + dir.z * distance], center);
    }),
    effect(() => stage.setMoving(store.dragging.value !== null)),
    effect(() => {
      const active = store.dragging.value ?? hovered.value;
      handles.highlight(active);
      stage.root.dataset.highlight = active ?? "";
      stage.requestRender();
    }),
    effect(() => {
      void theme?.value;
      stage.requestRender();
    }),
    // Locked handles (lock=…): marked in the view, a tooltip on hover, one line on what moves.
    effect(() => {
      const settings = store.settings.value;
      const locked = HANDLE_NAMES.filter((name) => isLocked(settings, name));
      handles.setLocked(locked);
      stage.root.dataset.locked = locked.join(" ");
      lockHint.update(settings);
      stage.requestRender();
    }),
    effect(() => {
      const name = hovered.value;
      stage.root.title = name && isLocked(store.settings.value, name) ? `${name} is fixed by this page` : "";
    }),
  ];

  const depthToggle = createDepthToggle(stage.root, () => stage.requestRender());
  const detachDrag = attachDrag({
    stage,
    handles,
    guide,
    onStart: (name) => actions.startDrag(name).ok,
    onMove: (name, position, step) =>
      actions.setHandle(name, draggedValue(store.scene.peek(), name, position, step), "user", false),
    onEnd: () => actions.endDrag(),
    onCancel: () => actions.cancelDrag(),
    onHover: (name) => (hovered.value = name),
    isLocked: (name) => isLocked(store.settings.peek(), name),
    onTouchPick: (name) => depthToggle.select(name && !isLocked(store.settings.peek(), name) ? name : null),
    touchDepth: () => depthToggle.active(),
  });

  /** Where the camera should be to frame the handles (and `extra`, e.g. the crossing). */
  function framing(scene: Scene, extra: readonly Vec3[] = []): { position: Vec3; target: Vec3 } {
    const points = HANDLE_NAMES.map((name) => handlePosition(scene, name));
    const { center, radius } = boundingSphere([...points, ...extra]);
    const { width, height } = stage.size;
    const reset = stage.root.querySelector<HTMLElement>(".rt-reset-view");
    // Keep the sphere above the bottom band the hint and "Reset view" cover, with a margin.
    const band = Math.min(height * 0.3, (reset?.offsetHeight ?? 28) + 16);
    const edge = Math.min(24, width * 0.05);
    const safe = frameBox(height, stage.camera.fov, edge, band);
    const distance = fitDistance(radius, safe.fovDeg, (width - 2 * edge) / safe.safeHeight, 1.12);
    const dir = new Vector3(...VIEW_FROM).normalize();
    // The sphere's centre drawn at the safe box's centre: shift the target down along the camera's up.
    const up = new Vector3(0, 0, 1).addScaledVector(dir, -dir.z).normalize();
    const shift = (safe.raise * 2 * distance * Math.tan((stage.camera.fov * Math.PI) / 360)) / Math.max(height, 1);
    const target: Vec3 = [center[0] - up.x * shift, center[1] - up.y * shift, center[2] - up.z * shift];
    return {
      position: [target[0] + dir.x * distance, target[1] + dir.y * distance, target[2] + dir.z * distance],
      target,
    };
  }

  let tween = 0;
  function moveCamera(to: { position: Vec3; target: Vec3 }, animate: boolean): void {
    if (tween) cancelAnimationFrame(tween);
    tween = 0;
    const reduce = window.matchMedia?.("(prefers-reduced-motion: reduce)").matches;
    if (!animate || reduce) return setCamera(to.position, to.target);
    const from = { position: stage.camera.position.toArray() as Vec3, target: stage.controls.target.toArray() as Vec3 };
    const t0 = performance.now();
    const mix = (a: Vec3, b: Vec3, k: number): Vec3 => [
      a[0] + (b[0] - a[0]) * k,
      a[1] + (b[1] - a[1]) * k,
      a[2] + (b[2] - a[2]) * k,
    ];
    const step = (now: number) => {
      const t = Math.min(1, (now - t0) / FRAME_TWEEN_MS);
      const k = t < 0.5 ? 2 * t * t : 1 - (-2 * t + 2) ** 2 / 2;
      setCamera(mix(from.position, to.position, k), mix(from.target, to.target, k));
      tween = t < 1 ? requestAnimationFrame(step) : 0;
    };
    tween = requestAnimationFrame(step);
  }

  const frame = (scene: Scene, animate = false) => moveCamera(framing(scene), animate);

  function setCamera(position: Vec3, target: Vec3): void {
    stage.camera.position.set(...position);
    stage.controls.target.set(...target);
    stage.controls.update(); // looks at the target and fires "change" → render
    stage.requestRender();
  }

  const removeHint = createHint(stage.root, () => frame(store.scene.peek(), true));
  frame(store.scene.peek());

  // A scene from outside a drag is framed; once Python's answer for it is in, the crossing too
  // when it lies near (a crossing far out along a nearly parallel ray would shrink the rest).
  let awaitingCrossing: Scene | null = null;
  let arrivals = store.sceneArrivals.peek();
  disposers.push(
    effect(() => {
      const n = store.sceneArrivals.value;
      if (n === arrivals) return;
      arrivals = n;
      const scene = store.scene.peek();
      awaitingCrossing = scene;
      frame(scene, true);
    }),
    effect(() => {
      const result = store.result.value;
      if (!awaitingCrossing || !store.current.value || !result?.ok) return;
      const scene = awaitingCrossing;
      awaitingCrossing = null;
      const point = result.intersect.point;
      if (!point || !answerShown.peek() || store.settings.peek().mode !== "ray") return;
      const around = boundingSphere(HANDLE_NAMES.map((name) => handlePosition(scene, name)));
      const far = Math.hypot(...sub(point, around.center));
      if (far > around.radius && far < 3 * around.radius) moveCamera(framing(scene, [point]), true);
    }),
  );
  const look = new Vector3();

  return {
    kind: "3d",
    quality: stage.quality,
    screenPosition: (name) => handles.screenPosition(stage, name),
    viewDirection() {
      stage.camera.getWorldDirection(look);
      return [look.x, look.y, look.z];
    },
    setCamera,
    cameraState: () => ({
      position: stage.camera.position.toArray() as unknown as Vec3,
      target: stage.controls.target.toArray() as unknown as Vec3,
    }),
    setFocus(names) {
      stage.root.dataset.focus = names.join(" ");
    },
    voxelCount: () => solid.voxelCount,
    voxelTriangles: () => solid.voxelTriangles,
    waitingGroups: () => staged.waiting,
    solidDrawnFaces: () => solid.drawnFaces,
    showConstruction(shown) {
      construction.setShown(shown);
      stage.requestRender();
    },
    construction: () => construction.drawn(),
    planeGeometry: () => {
      flushPlane();
      return {
        ...plane.geometry(),
        planeShown: plane.group.visible && plane.geometry().corners !== null,
        ray: ray.segments(),
      };
    },
    distanceRegion: () => (regions.group.visible ? regions.highlighted : null),
    showAnswer(visible) {
      answerShown.value = visible;
    },
    drawnColor(name) {
      const object = stage.scene.getObjectByName(name) as Partial<{ material: { color?: Color } }> | undefined;
      const color = object?.material?.color;
      return color ? `#${color.getHexString()}` : null;
    },
    capture() {
      // Same frame as the read: the drawing buffer is cleared after a frame is composited.
      staged.finish();
      flushPlane();
      stage.renderer.render(stage.scene, stage.camera);
      return { canvas: stage.canvas, root: stage.root };
    },
    dispose() {
      staged.dispose();
      if (tween) cancelAnimationFrame(tween);
      removeLook();
      detachDrag();
      depthToggle.dispose();
      for (const dispose of disposers) dispose();
      removePlane();
      removeLayout();
      removeLabels();
      removeHint();
      lockHint.dispose();
      fan.dispose();
      solid.dispose();
      stage.dispose();
    },
  };
}
