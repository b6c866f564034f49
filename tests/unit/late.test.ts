import { afterEach, beforeEach, describe, expect, it, vi } from "vitest";
import { createApp, LATE_MS } from "../../web/src/state/actions";
import { DEFAULT_SCENE, type Scene } from "../../web/src/state/scene";
import { DEFAULT_SETTINGS } from "../../web/src/state/settings";
import { DEFAULT_ANSWER } from "./fixtures";
import type { Result } from "../../web/src/state/result";

const answerFor = (scene = DEFAULT_SCENE): Result => ({ ...DEFAULT_ANSWER, scene }) as Result;
const moved = (dz: number) => ({
  ...DEFAULT_SCENE,
  P: [DEFAULT_SCENE.P[0], DEFAULT_SCENE.P[1], DEFAULT_SCENE.P[2] + dz] as const,
});

function setup() {
  const app = createApp({ scene: DEFAULT_SCENE, settings: DEFAULT_SETTINGS, problems: [] });
  const { store, actions } = app;
  return {
    store,
    stop: () => app.dispose(),
    answer: (scene: Scene = store.scene.peek()) => actions.receiveResult(answerFor(scene)),
    move: (scene: Scene) => actions.setScene(scene),
  };
}

describe("late and current", () => {
  beforeEach(() => vi.useFakeTimers());
  afterEach(() => vi.useRealTimers());

  it("marks an answer late only after it has trailed the scene for LATE_MS", () => {
    const { store, stop, answer, move } = setup();
    answer();
    move(moved(0.1));
    vi.advanceTimersByTime(LATE_MS - 1);
    expect(store.late.value).toBe(false);
    move(moved(0.2)); // still behind: the clock keeps running from the first miss
    vi.advanceTimersByTime(1);
    expect(store.late.value).toBe(true);
    expect(store.current.value).toBe(false);
    answer();
    expect(store.late.value).toBe(false);
    expect(store.current.value).toBe(true);
    stop();
  });

  it("never marks a drag that Python keeps up with", () => {
    const { store, stop, answer, move } = setup();
    for (let i = 1; i <= 100; i++) {
      move(moved(i / 100));
      vi.advanceTimersByTime(16);
      answer();
      expect(store.late.value).toBe(false);
    }
    vi.advanceTimersByTime(10 * LATE_MS);
    expect(store.late.value).toBe(false);
    stop();
  });

  it("is not late before the first answer", () => {
    const { store, stop, answer, move } = setup();
    move(moved(1));
    vi.advanceTimersByTime(10 * LATE_MS);
    expect(store.late.value).toBe(false);
    stop();
  });
});
