import { afterEach, beforeEach, describe, expect, it, vi } from "vitest";
import { SolverClient } from "../../web/src/solver/client";
import { FakeWorker as BaseWorker, at, fakeClient } from "./fake-worker";
import type { EngineState, Result } from "../../web/src/state/result";
import { DEFAULT_SCENE } from "../../web/src/state/scene";

class FakeWorker extends BaseWorker {
  solves() {
    return this.of("solve");
  }
  answerLast(json = '{"ok": true}'): void {
    const last = this.solves().at(-1)!;
    this.emit({ type: "answer", id: last.id, json, ms: 0.1 });
  }
}

function setup() {
  const engine: EngineState[] = [];
  const results: Result[] = [];
  const t = fakeClient(FakeWorker, {
    onEngine: (s) => engine.push(s),
    onResult: (r) => results.push(r),
    solveTimeoutMs: 1000,
    startTimeoutMs: 5000,
  });
  return { ...t, engine, results, ready: () => t.ready({ numpy: "2.4.3" }) };
}

beforeEach(() => vi.useFakeTimers());
afterEach(() => vi.useRealTimers());

describe("SolverClient", () => {
  it("sends init first and nothing else until Python is ready", () => {
    const t = setup();
    t.client.solve(at(1));
    expect(t.worker().sent.map((m) => m.type)).toEqual(["init"]);
    expect(t.engine.at(-1)?.state).toBe("loading");
    t.ready();
    expect(t.engine.at(-1)).toMatchObject({ state: "ready", versions: { numpy: "2.4.3" } });
    expect(
      t
        .worker()
        .solves()
        .map((m) => m.scene),
    ).toEqual([at(1)]);
  });

  it("keeps at most one request in flight and lets the latest scene win", () => {
    const t = setup();
    t.ready();
    for (let i = 0; i < 1000; i++) t.client.solve(at(i));
    expect(t.worker().solves()).toHaveLength(1); // only the first went out
    t.worker().answerLast();
    expect(
      t
        .worker()
        .solves()
        .map((m) => m.scene),
    ).toEqual([at(0), at(999)]);
    t.worker().answerLast();
    expect(t.results.map((r) => r.scene)).toEqual([at(0), at(999)]);
    expect(t.worker().solves()).toHaveLength(2); // nothing queued behind
  });

  it("tags each result with the scene it answers and parses Python's JSON", () => {
    const t = setup();
    t.ready();
    t.client.solve(at(1));
    t.worker().answerLast('{"ok": false, "error": "v2 must be finite"}');
    expect(t.results[0]).toMatchObject({ ok: false, error: "v2 must be finite", scene: at(1), ms: 0.1 });
  });

  it("does not re-send a scene identical to the one just sent", () => {
    const t = setup();
    t.ready();
    t.client.solve(at(1));
    t.worker().answerLast();
    t.client.solve(at(1));
    expect(t.worker().solves()).toHaveLength(1);
  });

  it("ignores answers it did not ask for (stale ids)", () => {
    const t = setup();
    t.ready();
    t.client.solve(at(1));
    t.worker().emit({ type: "answer", id: 999, json: '{"ok": true}', ms: 0 });
    expect(t.results).toHaveLength(0);
  });

  it("restarts a crashed worker and re-solves the latest scene", () => {
    const t = setup();
    t.ready();
    t.client.solve(at(1));
    t.client.solve(at(2));
    t.worker().onerror?.({ message: "boom" } as ErrorEvent);
    expect(t.workers[0]!.terminated).toBe(true);
    expect(t.workers).toHaveLength(2);
    expect(t.engine.at(-1)).toMatchObject({ state: "loading" });
    expect((t.engine.at(-1) as { stage: string }).stage).toContain("boom");
    t.ready();
    expect(
      t
        .worker()
        .solves()
        .map((m) => m.scene),
    ).toEqual([at(2)]);
  });

  it("re-solves the in-flight scene after a crash when nothing newer waits", () => {
    const t = setup();
    t.ready();
    t.client.solve(at(1));
    t.worker().onerror?.({ message: "boom" } as ErrorEvent);
    t.ready();
    expect(
      t
        .worker()
        .solves()
        .map((m) => m.scene),
    ).toEqual([at(1)]);
  });

  it("stops a solve that runs too long and restarts", () => {
    const t = setup();
    t.ready();
    t.client.solve(at(1));
    vi.advanceTimersByTime(1001);
    expect(t.workers).toHaveLength(2);
    expect((t.engine.at(-1) as { stage: string }).stage).toMatch(/did not answer within 1 s/);
  });

  it("gives up after repeated crashes instead of looping, and Retry starts again", () => {
    const t = setup();
    for (let i = 0; i < 4; i++) t.worker().onerror?.({ message: "boom" } as ErrorEvent);
    expect(t.engine.at(-1)).toMatchObject({ state: "error" });
    const count = t.workers.length;
    t.client.restart();
    expect(t.workers).toHaveLength(count + 1);
    expect(t.engine.at(-1)?.state).toBe("loading");
  });

  it("reports a failed start (missing runtime file) as an error, and a start that hangs", () => {
    const t = setup();
    t.worker().emit({ type: "failed", message: "numpy failed to load" });
    expect(t.engine.at(-1)).toEqual({ state: "error", message: "numpy failed to load" });
    t.client.restart();
    vi.advanceTimersByTime(5001);
    expect(t.engine.at(-1)).toMatchObject({ state: "error" });
  });

  it("ignores messages from a worker it already replaced", () => {
    const t = setup();
    const old = t.worker();
    t.client.restart();
    old.emit({ type: "ready", versions: {}, startMs: 1, fromSnapshot: false });
    expect(t.engine.at(-1)?.state).toBe("loading");
  });
});

describe("SolverClient where no worker can be made", () => {
  it("says so plainly (error state) instead of hanging or throwing", () => {
    const engine: EngineState[] = [];
    const client = new SolverClient({
      createWorker: () => {
        throw new DOMException("Script at 'x' cannot be accessed from origin 'null'.", "SecurityError");
      },
      init: { type: "init", indexURL: "http://x/pyodide/", sources: [] },
      onEngine: (s) => engine.push(s),
      onResult: () => {},
    });
    client.solve(DEFAULT_SCENE);
    expect(engine.at(-1)).toMatchObject({ state: "error" });
    expect((engine.at(-1) as { message: string }).message).toMatch(/cannot start in this frame/);
  });
});
