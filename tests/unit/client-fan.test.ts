// The client's ray-fan channel and its idle heartbeat (see client.test.ts for single solves).
import { afterEach, beforeEach, describe, expect, it, vi } from "vitest";
import { SolverClient } from "../../web/src/solver/client";
import type { ToWorker } from "../../web/src/solver/protocol";
import { FakeWorker as BaseWorker, at, fakeClient } from "./fake-worker";
import type { EngineState } from "../../web/src/state/result";
import type { FanResult } from "../../web/src/state/fan";

class FakeWorker extends BaseWorker {
  answerFan(): void {
    const last = this.of("fan").at(-1)!;
    const count = last.directions.length / 3;
    this.emit({ type: "fan-answer", id: last.id, buffer: new ArrayBuffer(38 * count), count, ms: 1 });
  }
}

function setup(heartbeatMs = 0) {
  const engine: EngineState[] = [];
  const fans: FanResult[] = [];
  const t = fakeClient(FakeWorker, {
    onEngine: (s) => engine.push(s),
    onFan: (f) => fans.push(f),
    solveTimeoutMs: 1000,
    loadTimeoutMs: 1000,
    fanTimeoutMs: 2000,
    heartbeatMs,
  });
  return { ...t, engine, fans };
}

beforeEach(() => vi.useFakeTimers());
afterEach(() => vi.useRealTimers());

describe("SolverClient ray fans", () => {
  it("waits for ready, keeps one fan in flight, and the latest request wins", () => {
    const t = setup();
    t.client.fan({ scene: at(1), count: 10, cone: null });
    expect(t.worker().of("fan")).toHaveLength(0);
    t.ready();
    expect(t.worker().of("fan")).toHaveLength(1);
    for (let x = 2; x <= 50; x++) t.client.fan({ scene: at(x), count: 10, cone: null });
    expect(t.worker().of("fan")).toHaveLength(1);
    t.worker().answerFan();
    expect(t.fans.map((f) => f.scene.P[0])).toEqual([1]);
    const sent = t.worker().of("fan");
    expect(sent).toHaveLength(2);
    expect(sent[1]!.scene.P[0]).toBe(50);
    t.worker().answerFan();
    expect(t.fans.at(-1)!.scene.P[0]).toBe(50);
  });

  it("transfers the directions' buffer instead of copying it", () => {
    const t = setup();
    t.ready();
    t.client.fan({ scene: at(1), count: 7, cone: null });
    const i = t.worker().sent.findIndex((m) => m.type === "fan");
    const message = t.worker().sent[i] as Extract<ToWorker, { type: "fan" }>;
    expect(message.directions.length).toBe(21);
    expect(t.worker().transfers[i]).toEqual([message.directions.buffer]);
  });

  it("re-sends an unanswered fan to the new worker after a restart", () => {
    const t = setup();
    t.ready();
    t.client.fan({ scene: at(3), count: 5, cone: null });
    vi.advanceTimersByTime(2500); // fan timeout: the worker is replaced
    expect(t.workers).toHaveLength(2);
    expect(t.workers[0]!.terminated).toBe(true);
    t.ready();
    expect(
      t
        .worker()
        .of("fan")
        .map((m) => m.scene.P[0]),
    ).toEqual([3]);
  });

  it("sends nothing more once fan mode ends", () => {
    const t = setup();
    t.client.fan({ scene: at(1), count: 5, cone: null });
    t.client.fan(null);
    t.ready();
    expect(t.worker().of("fan")).toHaveLength(0);
  });
});

describe("SolverClient heartbeat", () => {
  it("pings an idle worker and restarts one that stopped answering", () => {
    const t = setup(100);
    t.ready();
    vi.advanceTimersByTime(100);
    const pings = t.worker().of("ping");
    expect(pings).toHaveLength(1);
    t.worker().emit({ type: "pong", id: pings[0]!.id });
    vi.advanceTimersByTime(200);
    expect(t.workers).toHaveLength(1); // it answered: no restart
    vi.advanceTimersByTime(500); // the next ping is never answered
    expect(t.workers).toHaveLength(2);
    expect(t.engine.at(-1)).toMatchObject({ state: "loading" });
    expect((t.engine.at(-1) as { stage: string }).stage).toMatch(/stopped answering/);
  });

  it("leaves a busy worker to the busy request's own watchdog (an edited solver that runs long)", () => {
    const t = setup(100);
    t.ready();
    vi.advanceTimersByTime(100); // a ping goes out…
    void t.client.loadSolver({ "intersect.py": "while True: pass" }, at(1)); // …then a long load
    vi.advanceTimersByTime(900); // far past 3 missed beats, but under the 1 s load timeout
    expect(t.workers).toHaveLength(1);
    vi.advanceTimersByTime(200); // the load's watchdog, not the heartbeat, stops it
    expect(t.workers).toHaveLength(2);
    expect((t.engine.at(-1) as { stage: string }).stage).not.toMatch(/stopped answering/);
  });

  it("counts any message as a sign of life", () => {
    const t = setup(100);
    t.ready();
    vi.advanceTimersByTime(100);
    t.client.fan({ scene: at(1), count: 3, cone: null });
    t.worker().answerFan();
    vi.advanceTimersByTime(250);
    expect(t.workers).toHaveLength(1);
  });

  it("is off by default", () => {
    const t = setup(0);
    t.ready();
    vi.advanceTimersByTime(10_000);
    expect(t.worker().of("ping")).toHaveLength(0);
  });
});

describe("SolverClient start-up watch", () => {
  it("notices a worker that dies while Python starts, within seconds, not after the start timeout", () => {
    const t = setup(1000);
    t.worker().emit({ type: "progress", stage: "Loading numpy…", progress: 0.5 });
    vi.advanceTimersByTime(25_000);
    expect(t.workers).toHaveLength(1); // busy starting is not dead
    vi.advanceTimersByTime(7_000);
    expect(t.workers).toHaveLength(2);
    expect((t.engine.at(-1) as { stage: string }).stage).toMatch(/stopped answering while Python was starting/);
  });

  it("counts progress messages as life during start-up", () => {
    const t = setup(1000);
    for (let i = 0; i < 60; i++) {
      vi.advanceTimersByTime(1000);
      t.worker().emit({ type: "progress", stage: "Loading…", progress: i / 60 });
    }
    expect(t.workers).toHaveLength(1);
  });
});

describe("SolverClient edited solvers and Reset", () => {
  it("tags answers with the solver that gave them, and Reset starts a fresh worker with the shipped one", async () => {
    const results: string[] = [];
    const {
      client,
      workers,
      worker: w,
      ready,
    } = fakeClient(FakeWorker, {
      onResult: (r) => results.push(r.solver ?? "?"),
    });
    ready();
    client.solve(at(1));
    w().emit({ type: "answer", id: w().last("solve").id, json: "{}", ms: 1 });
    const loaded = client.loadSolver({ "intersect.py": "x" }, at(1));
    w().emit({ type: "loaded", id: w().last("load").id, ok: true, traceback: "" });
    expect(await loaded).toEqual({ ok: true });
    w().emit({ type: "answer", id: w().last("solve").id, json: "{}", ms: 1 });
    const fresh = client.freshStart();
    expect(workers).toHaveLength(2);
    expect(workers[0]!.terminated).toBe(true);
    ready();
    expect(await fresh).toEqual({ ok: true });
    w().emit({ type: "answer", id: w().last("solve").id, json: "{}", ms: 1 });
    expect(results).toEqual(["shipped", "edited", "shipped"]);
  });
});
