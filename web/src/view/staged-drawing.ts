// The first frame draws only what a drag needs. Without a GPU, Chromium's WebGL (SwiftShader)
// compiles shaders and their pipelines on the CPU, about 0.1 s for each kind of material, and a
// frame waits for all of its own: the default scene's first frame used to wait 1.1–1.7 s for
// ten. So the groups in `later` are kept off the first frame and come in a step per idle moment,
// each step compiled first with every material below it. On a GPU they simply arrive a few
// frames later.
import type { Camera, Object3D, Scene, WebGLRenderer } from "three";

/** A layer the view's camera never sees: what waits for its turn is moved there. */
export const WAITING_LAYER = 31;

export interface StagedDrawing {
  /** Steps of `later` not taken yet. */
  readonly waiting: number;
  /** Shows everything now (a capture must show the whole scene). */
  finish(): void;
  /** Stops the schedule (the view is going away). */
  dispose(): void;
}

export interface StageTarget {
  readonly renderer: Pick<WebGLRenderer, "compile">;
  readonly scene: Scene;
  readonly camera: Camera;
  requestRender(): void;
}

type Drawable = Object3D & { isMesh?: boolean; isLine?: boolean; isPoints?: boolean };
const drawable = (o: Drawable): boolean => Boolean(o.isMesh || o.isLine || o.isPoints);

/** A frame, then an idle moment of the main thread (200 ms at most). */
export function afterFrameWhenIdle(): Promise<void> {
  return new Promise((resolve) => {
    requestAnimationFrame(() => {
      if (typeof requestIdleCallback === "function") requestIdleCallback(() => resolve(), { timeout: 200 });
      else setTimeout(resolve, 0);
    });
  });
}

/**
 * Holds every drawable object below each step of `later` back from the camera, then takes one
 * step per `wait()`: compile its groups, give the objects their layers back, ask for a frame.
 * Objects added to a group after this call are drawn at once, as usual.
 */
export function stageDrawing(
  target: StageTarget,
  later: readonly (readonly Object3D[])[],
  wait: () => Promise<void> = afterFrameWhenIdle,
): StagedDrawing {
  const steps = later.map((groups) => {
    const held: [Object3D, number][] = [];
    for (const group of groups)
      group.traverse((object) => {
        if (!drawable(object)) return;
        held.push([object, object.layers.mask]);
        object.layers.set(WAITING_LAYER);
      });
    return { groups, held };
  });
  let next = 0;
  let stopped = false;

  const take = (step: (typeof steps)[number]): void => {
    for (const group of step.groups) target.renderer.compile(group, target.camera, target.scene);
    for (const [object, mask] of step.held) object.layers.mask = mask;
  };

  void (async () => {
    while (next < steps.length) {
      await wait();
      if (stopped || next >= steps.length) return; // disposed, or finish() took the rest
      take(steps[next++]!);
      target.requestRender();
    }
  })();

  return {
    get waiting() {
      return steps.length - next;
    },
    finish() {
      // What is still held is shown; compiling is left to the render that follows.
      for (; next < steps.length; next++) for (const [object, mask] of steps[next]!.held) object.layers.mask = mask;
    },
    dispose() {
      stopped = true;
    },
  };
}
