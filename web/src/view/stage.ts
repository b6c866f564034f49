// The stage: renderer, label renderer, camera, orbit controls, lights, resize and
// render-on-demand (one render per animation frame at most, none while idle).
import {
  Color,
  DirectionalLight,
  HemisphereLight,
  PerspectiveCamera,
  Scene as ThreeScene,
  Vector2,
  Vector3,
  WebGLRenderer,
  type Object3D,
} from "three";
import { OrbitControls } from "three/addons/controls/OrbitControls.js";
import { CSS2DRenderer } from "three/addons/renderers/CSS2DRenderer.js";
import { LineMaterial } from "three/addons/lines/LineMaterial.js";
import { worldPerPixel } from "./math";
import { probeQuality, type Quality } from "./quality";
import { colorOf } from "../state/palette";
import { themed } from "./theme";

/** The light theme's, until the view's look (view/theme.ts) says which theme it is. */
const BACKGROUND = colorOf("light", "page.bg");

/** Called before every render with the stage, to lay out things that keep a constant screen size. */
export type LayoutHook = (stage: Stage) => void;

export interface Stage {
  readonly root: HTMLElement;
  readonly canvas: HTMLCanvasElement;
  readonly renderer: WebGLRenderer;
  readonly scene: ThreeScene;
  readonly camera: PerspectiveCamera;
  readonly controls: OrbitControls;
  /** Viewport size in CSS pixels. */
  readonly size: { width: number; height: number };
  /** How finely this machine draws (view/quality.ts). */
  readonly quality: Quality;
  /** Something moves (a drag, an orbit): draw at the quality's moving resolution until false. */
  setMoving(moving: boolean): void;
  /** Ask for a render in the next animation frame (many calls, one render). */
  requestRender(): void;
  /** Register a hook run before each render; returns its removal. */
  onLayout(hook: LayoutHook): () => void;
  /** World units per CSS pixel at the depth of `point`. */
  worldPerPixelAt(point: Vector3): number;
  /** `point` projected to canvas CSS pixels (x right, y down). */
  toScreen(point: Vector3, out: Vector2): Vector2;
  /** The world point drawn (dx, dy) CSS pixels (y down) from `point`, at the same depth. */
  offsetOnScreen(point: Vector3, dx: number, dy: number, out: Vector3): Vector3;
  dispose(): void;
}

export function createStage(container: HTMLElement, quality: Quality = probeQuality()): Stage {
  const root = document.createElement("div");
  root.className = "rt-view";
  root.dataset.testid = "view";
  container.append(root);

  const renderer = new WebGLRenderer({ antialias: quality.antialias, alpha: false });
  renderer.setPixelRatio(quality.restRatio);
  renderer.setClearColor(new Color(BACKGROUND), 1);
  const canvas = renderer.domElement;
  canvas.className = "rt-canvas";
  root.append(canvas);

  const labels = new CSS2DRenderer();
  labels.domElement.className = "rt-labels";
  root.append(labels.domElement);

  const scene = new ThreeScene();
  scene.background = new Color(BACKGROUND);
  scene.add(
    themed(new HemisphereLight(undefined, undefined, 2.2), { color: "scene.sky", groundColor: "scene.ground" }),
  );
  const sun = themed(new DirectionalLight(undefined, 1.6), { color: "scene.sun" });
  sun.position.set(3, -2, 6);
  scene.add(sun);

  const camera = new PerspectiveCamera(40, 1, 0.05, 2000);
  camera.up.set(0, 0, 1); // z-up world: the default triangle lies in z = 0, P above it
  camera.position.set(4, -5, 4);

  const controls = new OrbitControls(camera, canvas);
  controls.enableDamping = false; // no animation loop: render only on change
  controls.minDistance = 0.2;
  controls.maxDistance = 300;
  controls.zoomToCursor = true;

  const size = { width: 1, height: 1 };
  const hooks = new Set<LayoutHook>();
  let frame = 0;
  let disposed = false;

  const stage: Stage = {
    root,
    canvas,
    renderer,
    scene,
    camera,
    controls,
    size,
    quality,
    setMoving(moving) {
      const ratio = moving ? quality.movingRatio : quality.restRatio;
      if (ratio === renderer.getPixelRatio() || disposed) return;
      renderer.setPixelRatio(ratio); // resizes, and so clears, the drawing buffer:
      render(); // draw again at once so no blank frame is shown
    },
    requestRender() {
      if (frame || disposed) return;
      frame = requestAnimationFrame(() => {
        frame = 0;
        render();
      });
    },
    onLayout(hook) {
      hooks.add(hook);
      return () => hooks.delete(hook);
    },
    worldPerPixelAt(point) {
      _toPoint.subVectors(point, camera.position);
      camera.getWorldDirection(_dir);
      return worldPerPixel(Math.max(_toPoint.dot(_dir), camera.near), camera.fov, size.height);
    },
    toScreen(point, out) {
      _toPoint.copy(point).project(camera);
      return out.set(((_toPoint.x + 1) / 2) * size.width, ((1 - _toPoint.y) / 2) * size.height);
    },
    offsetOnScreen(point, dx, dy, out) {
      const wpp = stage.worldPerPixelAt(point);
      _right.setFromMatrixColumn(camera.matrixWorld, 0);
      _up.setFromMatrixColumn(camera.matrixWorld, 1);
      return out
        .copy(point)
        .addScaledVector(_right, dx * wpp)
        .addScaledVector(_up, -dy * wpp);
    },
    dispose() {
      disposed = true;
      if (frame) cancelAnimationFrame(frame);
      observer.disconnect();
      controls.removeEventListener("change", stage.requestRender);
      controls.dispose();
      scene.traverse(disposeObject);
      renderer.dispose();
      root.remove();
    },
  };
  const _toPoint = new Vector3();
  const _dir = new Vector3();
  const _right = new Vector3();
  const _up = new Vector3();

  function render(): void {
    if (disposed) return;
    camera.updateMatrixWorld();
    for (const hook of hooks) hook(stage);
    renderer.render(scene, camera);
    labels.render(scene, camera);
  }

  function resize(width: number, height: number): void {
    const w = Math.max(1, Math.round(width));
    const h = Math.max(1, Math.round(height));
    if (w === size.width && h === size.height) return;
    size.width = w;
    size.height = h;
    renderer.setSize(w, h);
    labels.setSize(w, h);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
    scene.traverse((object) => {
      const material = (object as Partial<{ material: unknown }>).material;
      if (material instanceof LineMaterial) material.resolution.set(w, h);
    });
    render(); // at once, so a resized (cleared) canvas is never shown blank
  }

  const observer = new ResizeObserver((entries) => {
    const box = entries[entries.length - 1]?.contentRect;
    if (box) resize(box.width, box.height);
  });
  observer.observe(root);
  const rect = root.getBoundingClientRect();
  resize(rect.width, rect.height);

  controls.addEventListener("change", stage.requestRender);
  controls.addEventListener("start", () => stage.setMoving(true));
  controls.addEventListener("end", () => stage.setMoving(false));
  return stage;
}

function disposeObject(object: Object3D): void {
  const o = object as Partial<{ geometry: { dispose(): void }; material: { dispose(): void } | { dispose(): void }[] }>;
  o.geometry?.dispose();
  const materials = Array.isArray(o.material) ? o.material : o.material ? [o.material] : [];
  for (const m of materials) m.dispose();
}
