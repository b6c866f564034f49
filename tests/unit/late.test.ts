import { afterEach, beforeEach, describe, expect, it, vi } from "vitest";
import { createStore } from "../../web/src/state/store";
import { LATE_MS, trackLate } from "../../web/src/state/late";
import { DEFAULT_SCENE } from "../../web/src/state/scene";
import { DEFAULT_ANSWER } from "./fixtures";
import type { Result } from "../../web/src/state/result";

const answerFor = (scene = DEFAULT_SCENE): Result => ({ ...DEFAULT_ANSWER, scene }) as Result;
const moved = (dz: number) => ({
  ...DEFAULT_SCENE,
  P: [DEFAULT_SCENE.P[0], DEFAULT_SCENE.P[1], DEFAULT_SCENE.P[2] + dz] as const,
});

describe("trackLate", () => {
  beforeEach(() => vi.useFakeTimers());
  afterEach(() => vi.useRealTimers());

  it("marks an answer late only after it has trailed the scene for LATE_MS", () => {
    const store = createStore(DEFAULT_SCENE);
    const stop = trackLate(store);
    store.result.value = answerFor();
    store.scene.value = moved(0.1);
    vi.advanceTimersByTime(LATE_MS - 1);
    expect(store.late.value).toBe(false);
    store.scene.value = moved(0.2); // still behind: the clock keeps running from the first miss
    vi.advanceTimersByTime(1);
    expect(store.late.value).toBe(true);
    store.result.value = answerFor(store.scene.value);
    expect(store.late.value).toBe(false);
    stop();
  });

  it("never marks a drag that Python keeps up with", () => {
    const store = createStore(DEFAULT_SCENE);
    const stop = trackLate(store);
    for (let i = 1; i <= 100; i++) {
      store.scene.value = moved(i / 100);
      vi.advanceTimersByTime(16);
      store.result.value = answerFor(store.scene.value);
      expect(store.late.value).toBe(false);
    }
    vi.advanceTimersByTime(10 * LATE_MS);
    expect(store.late.value).toBe(false);
    stop();
  });

  it("is not late before the first answer", () => {
    const store = createStore(DEFAULT_SCENE);
    const stop = trackLate(store);
    store.scene.value = moved(1);
    vi.advanceTimersByTime(10 * LATE_MS);
    expect(store.late.value).toBe(false);
    stop();
  });
});
