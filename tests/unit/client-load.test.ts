// SolverClient.loadSolver: edited solver files (the Python tab) go to the worker one request at
// a time, a refused edit keeps the last good result, and a hang is stopped by the watchdog.
import { afterEach, beforeEach, describe, expect, it, vi } from "vitest";
import { SolverClient, type LoadOutcome } from "../../web/src/solver/client";
import { FakeWorker, at, fakeClient } from "./fake-worker";

function setup() {
  const results: string[] = [];
  const t = fakeClient(FakeWorker, {
    onResult: (r) => results.push(JSON.stringify(r.scene)),
    solveTimeoutMs: 1000,
    loadTimeoutMs: 1000,
  });
  t.ready();
  return { ...t, results };
}

beforeEach(() => vi.useFakeTimers());
afterEach(() => vi.useRealTimers());

describe("SolverClient.loadSolver", () => {
  it("waits for the solve in flight, then sends the files, then solves the latest scene again", async () => {
    const t = setup();
    t.client.solve(at(1));
    const outcome = t.client.loadSolver({ "intersect.py": "x = 1" }, at(1));
    expect(t.worker().sent.map((m) => m.type)).toEqual(["init", "solve"]);
    t.worker().emit({ type: "answer", id: t.worker().last("solve").id, json: '{"ok":true}', ms: 1 });
    expect(t.worker().last("load")).toMatchObject({ files: { "intersect.py": "x = 1" }, scene: at(1) });
    t.worker().emit({ type: "loaded", id: t.worker().last("load").id, ok: true, traceback: "" });
    expect(await outcome).toEqual({ ok: true });
    // The same scene is solved again, by the new solver.
    expect(t.worker().sent.map((m) => m.type)).toEqual(["init", "solve", "load", "solve"]);
    expect(t.worker().last("solve").scene).toEqual(at(1));
  });

  it("passes a refused edit's traceback on and sends no new solve", async () => {
    const t = setup();
    const outcome = t.client.loadSolver({ "web.py": "def (" }, at(2));
    t.worker().emit({ type: "loaded", id: t.worker().last("load").id, ok: false, traceback: "SyntaxError" });
    expect(await outcome).toEqual({ ok: false, traceback: "SyntaxError" });
    expect(t.worker().sent.map((m) => m.type)).toEqual(["init", "load"]);
  });

  it("stops an edit that never returns and restarts Python with the shipped solver", async () => {
    const t = setup();
    t.client.solve(at(3));
    t.worker().emit({ type: "answer", id: t.worker().last("solve").id, json: '{"ok":true}', ms: 1 });
    let outcome: LoadOutcome | null = null;
    void t.client.loadSolver({ "intersect.py": "while True: pass" }, at(3)).then((o) => (outcome = o));
    vi.advanceTimersByTime(1001);
    await Promise.resolve();
    expect(outcome).toMatchObject({ ok: false, stopped: expect.stringContaining("did not return within 1 s") });
    expect(t.workers).toHaveLength(2);
    expect(t.workers[1]!.sent.map((m) => m.type)).toEqual(["init"]); // shipped sources only
    t.worker().emit({ type: "ready", versions: {}, startMs: 1, fromSnapshot: false });
    expect(t.worker().last("solve").scene).toEqual(at(3)); // the scene is solved again
  });
});
