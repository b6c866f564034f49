// "Look at it straight on" (the lecture's "more convenient view"): one button turns the camera
// smoothly to look along −n at the triangle, and back. The normal is Python's (result.intersect);
// with prefers-reduced-motion the camera jumps instead of turning.
import type { Store } from "../state/store";
import type { Vec3 } from "../state/scene";
import type { ViewHandle } from "../view";

const DURATION_MS = 700;

const sub = (a: Vec3, b: Vec3): Vec3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const len = (a: Vec3) => Math.hypot(...a);
const scale = (a: Vec3, s: number): Vec3 => [a[0] * s, a[1] * s, a[2] * s];
const add = (a: Vec3, b: Vec3): Vec3 => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];

/** Direction a → b at t ∈ [0, 1] on the great circle (unit vectors), for a turn, not a cut. */
export function slerp(a: Vec3, b: Vec3, t: number): Vec3 {
  const dot = Math.max(-1, Math.min(1, a[0] * b[0] + a[1] * b[1] + a[2] * b[2]));
  const angle = Math.acos(dot);
  if (angle < 1e-6) return b;
  const s = Math.sin(angle);
  const wa = Math.sin((1 - t) * angle) / s;
  const wb = Math.sin(t * angle) / s;
  const out = add(scale(a, wa), scale(b, wb));
  return scale(out, 1 / (len(out) || 1));
}

const ease = (t: number) => (t < 0.5 ? 2 * t * t : 1 - (-2 * t + 2) ** 2 / 2);

/** Moves the camera to (position, target) along a turn around the targets; resolves at the end. */
export function tweenCamera(view: ViewHandle, position: Vec3, target: Vec3): Promise<void> {
  const reduce = window.matchMedia?.("(prefers-reduced-motion: reduce)").matches;
  const from = view.cameraState();
  if (reduce) {
    view.setCamera(position, target);
    return Promise.resolve();
  }
  const offA = sub(from.position, from.target);
  const offB = sub(position, target);
  const [dA, dB] = [len(offA), len(offB)];
  const [uA, uB] = [scale(offA, 1 / (dA || 1)), scale(offB, 1 / (dB || 1))];
  const t0 = performance.now();
  return new Promise((resolve) => {
    const frame = (now: number) => {
      const t = Math.min(1, (now - t0) / DURATION_MS);
      const k = ease(t);
      const tgt = add(from.target, scale(sub(target, from.target), k));
      const dir = slerp(uA, uB, k);
      view.setCamera(t === 1 ? position : add(tgt, scale(dir, dA + (dB - dA) * k)), t === 1 ? target : tgt);
      if (t < 1) requestAnimationFrame(frame);
      else resolve();
    };
    requestAnimationFrame(frame);
  });
}

/** The face-on camera: the button in the view's corner, and the walkthrough's step that turns it. */
export interface FaceOn {
  /** Turns to look straight on; false when it cannot (no normal yet, the flat drawing) or already does. */
  look(): Promise<boolean>;
  /** Turns back to the view before look(), if the camera is face-on. */
  back(): Promise<void>;
  /** "free", "moving" or "face-on" (the button's data-state). */
  state(): string;
  dispose(): void;
}

const NONE: FaceOn = {
  look: () => Promise.resolve(false),
  back: () => Promise.resolve(),
  state: () => "free",
  dispose: () => {},
};

/** The "Face on" button in a corner of the 3D view. */
export function mountFaceOn(container: HTMLElement, store: Store, view: ViewHandle): FaceOn {
  if (view.kind === "flat") return NONE; // the flat drawing is face-on already
  const button = document.createElement("button");
  button.type = "button";
  button.className = "rt-face-on";
  button.dataset.testid = "face-on";
  button.dataset.state = "free";
  button.textContent = "Look straight on";
  button.title = "Turn the camera to look along −n at the triangle (and back)";
  container.append(button);
  let saved: { position: Vec3; target: Vec3 } | null = null;
  // One turn at a time: a step's turn waits for the one under way.
  let queue: Promise<unknown> = Promise.resolve();
  const queued = <T>(run: () => Promise<T>): Promise<T> => {
    const next = queue.then(run);
    queue = next.catch(() => {});
    return next;
  };

  async function back(): Promise<void> {
    if (!saved) return;
    const to = saved;
    saved = null;
    button.dataset.state = "moving";
    await tweenCamera(view, to.position, to.target);
    button.dataset.state = "free";
    button.textContent = "Look straight on";
  }

  async function look(): Promise<boolean> {
    if (saved) return false;
    const result = store.result.peek();
    const n = result?.ok ? result.intersect.normal : null;
    if (!n || !(len(n) > 0)) return false; // a degenerate triangle has no face to look at
    const s = store.scene.peek();
    const centroid = scale(add(add(s.v1, s.v2), s.v3), 1 / 3);
    const now = view.cameraState();
    const distance = len(sub(now.position, now.target));
    saved = now;
    button.dataset.state = "moving";
    await tweenCamera(view, add(centroid, scale(n, distance / len(n))), centroid);
    button.dataset.state = "face-on";
    button.textContent = "Back to 3D view";
    return true;
  }

  button.addEventListener("click", () => {
    if (button.dataset.state === "moving") return;
    void queued<unknown>(() => (saved ? back() : look()));
  });
  return {
    look: () => queued(look),
    back: () => queued(back),
    state: () => button.dataset.state ?? "free",
    dispose: () => button.remove(),
  };
}
