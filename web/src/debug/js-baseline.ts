// The benchmark's JavaScript baseline (npm run bench, js_rays_per_s): the same fan of rays the
// worker solves with numpy, intersected one by one with three.js's Ray.intersectTriangle on the
// main thread. Not used by the app itself; reached through window.__raytri.bench (debug/hooks.ts).
import { Ray, Vector3 } from "three";
import { fanRays } from "../state/fan";
import type { Scene } from "../state/scene";

export function threeRaysPerSecond(scene: Scene, count: number): { hits: number; ms: number; raysPerSecond: number } {
  const directions = fanRays(scene, count);
  const [a, b, c] = [new Vector3(...scene.v1), new Vector3(...scene.v2), new Vector3(...scene.v3)];
  const ray = new Ray(new Vector3(...scene.P), new Vector3());
  const target = new Vector3();
  const t0 = performance.now();
  let hits = 0;
  for (let i = 0; i < count; i++) {
    // Ray.direction must be unit length for three.js; normalising is part of its cost.
    ray.direction.set(directions[3 * i]!, directions[3 * i + 1]!, directions[3 * i + 2]!).normalize();
    if (ray.intersectTriangle(a, b, c, false, target)) hits++;
  }
  const ms = performance.now() - t0;
  return { hits, ms, raysPerSecond: count / (ms / 1000) };
}
