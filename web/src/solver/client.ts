// The main thread's side of the solver: owns the worker, coalesces requests and restarts a
// worker that dies or stops answering. At most one request is in flight; while it runs, newer
// scenes replace each other, so a drag storm builds no queue and the last scene always wins.
import type { EngineState, Result, SolverAnswer } from "../state/result";
import { sameScene, type Scene } from "../state/scene";
import type { FanResult } from "../state/fan";
import { FanChannel, type FanJob } from "./fan-channel";
import type { FromWorker, ToWorker, WorkerLike } from "./protocol";

export interface SolverClientOptions {
  createWorker: () => WorkerLike;
  init: Extract<ToWorker, { type: "init" }>;
  onEngine: (state: EngineState) => void;
  onResult: (result: Result) => void;
  /** A solve that takes longer than this is stopped and the worker restarted. */
  solveTimeoutMs?: number;
  /** Start-up (runtime + numpy + solver) longer than this is reported as an error. */
  startTimeoutMs?: number;
  /** More automatic restarts than this within a minute end in the error state (no loop). */
  maxRestarts?: number;
  /** Ray fans (mode=fan): answers and refusals. */
  onFan?: (result: FanResult) => void;
  onFanError?: (job: FanJob, message: string) => void;
  fanTimeoutMs?: number;
  /**
   * While idle, ping the worker this often and restart it if a ping is not answered within
   * 3 × this, so a worker that died silently (terminated) is noticed without a request. 0 = off.
   */
  heartbeatMs?: number;
}

interface InFlight {
  id: number;
  scene: Scene;
}

/** How a request to run edited solver files ended. */
export type LoadOutcome =
  | { ok: true }
  /** Python refused the files (syntax or runtime error); the last good solver keeps running. */
  | { ok: false; traceback: string }
  /** The worker was stopped (too slow, or crashed) and restarted with the shipped solver. */
  | { ok: false; stopped: string };

interface LoadRequest {
  id: number;
  files: Record<string, string>;
  scene: Scene;
  resolve: (outcome: LoadOutcome) => void;
}

export class SolverClient {
  private worker: WorkerLike | null = null;
  private ready = false;
  private nextId = 1;
  private inFlight: InFlight | null = null;
  private pending: Scene | null = null;
  private lastSent: Scene | null = null;
  private timer: ReturnType<typeof setTimeout> | null = null;
  private restarts: number[] = [];
  /** Edited solver files waiting to be sent, or sent and not yet answered. */
  private load: LoadRequest | null = null;
  private loadSent = false;
  private stopReason = "";
  private readonly solveTimeoutMs: number;
  private readonly startTimeoutMs: number;
  private readonly maxRestarts: number;
  private readonly fanChannel: FanChannel;
  private heartbeat: ReturnType<typeof setInterval> | null = null;
  private pingSentAt: number | null = null;
  private readonly asked = new Map<number, (json: string) => void>();

  constructor(private readonly options: SolverClientOptions) {
    this.solveTimeoutMs = options.solveTimeoutMs ?? 5000;
    this.startTimeoutMs = options.startTimeoutMs ?? 120_000;
    this.maxRestarts = options.maxRestarts ?? 3;
    this.fanChannel = new FanChannel({
      send: (message, transfer) => this.worker?.postMessage(message, transfer),
      onResult: (result) => options.onFan?.(result),
      onError: (job, message) => options.onFanError?.(job, message),
      onTimeout: (why) => this.crashed(this.worker, why),
      timeoutMs: options.fanTimeoutMs ?? 15_000,
    });
    this.boot("Loading Python (Pyodide) and numpy…");
  }

  /** Ask for a ray fan; latest wins, one in flight, independent of single solves. */
  fan(job: FanJob | null): void {
    if (job) this.fanChannel.request(job);
    else this.fanChannel.cancel();
  }

  /**
   * Solve one scene outside the coalescing pipeline (tests and the benchmark: many scenes
   * back to back without redrawing the page). Resolves with Python's JSON answer.
   */
  ask(scene: Scene): Promise<string> {
    if (!this.ready || !this.worker) return Promise.reject(new Error("Python is not ready"));
    const id = this.nextId++;
    this.worker.postMessage({ type: "solve", id, scene });
    return new Promise((resolve) => this.asked.set(id, resolve));
  }

  /** Test hook: end the worker the way a crash would, without telling the client. */
  killWorkerForTest(): void {
    this.worker?.terminate();
  }

  /** Ask for the answer to `scene`. Cheap to call on every pointer move. */
  solve(scene: Scene): void {
    this.pending = scene;
    this.pump();
  }

  /** Start a fresh worker (the Retry button, or after a crash); the latest scene is re-solved. */
  restart(stage = "Restarting Python…"): void {
    // The new worker may run another solver (the shipped one): solve the latest scene again.
    this.pending ??= this.inFlight?.scene ?? this.lastSent;
    this.boot(stage);
  }

  dispose(): void {
    this.stopWorker();
  }

  /**
   * Run edited solver files instead of the current ones (the Python tab). They are tried on
   * `scene` first; a watchdog stops a solver that never returns (the worker restarts with the
   * shipped solver). On success the latest scene is solved again with the new solver.
   */
  loadSolver(files: Record<string, string>, scene: Scene): Promise<LoadOutcome> {
    this.load?.resolve({ ok: false, stopped: "replaced by a newer edit" });
    return new Promise((resolve) => {
      this.load = { id: this.nextId++, files, scene, resolve };
      this.loadSent = false;
      this.pump();
    });
  }

  private sendLoad(): boolean {
    if (!this.load || this.loadSent || !this.worker) return false;
    this.loadSent = true;
    const { id, files, scene } = this.load;
    this.arm(this.solveTimeoutMs, () =>
      this.crashed(this.worker, `the solver did not return within ${this.solveTimeoutMs / 1000} s`),
    );
    this.worker.postMessage({ type: "load", id, files, scene });
    return true;
  }

  private loaded(message: Extract<FromWorker, { type: "loaded" }>): void {
    if (!this.load || message.id !== this.load.id) return;
    this.clearTimer();
    const { resolve } = this.load;
    this.load = null;
    this.loadSent = false;
    if (message.ok) {
      // Solve the latest scene again, with the new solver.
      this.pending = this.pending ?? this.lastSent;
      this.lastSent = null;
    }
    resolve(message.ok ? { ok: true } : { ok: false, traceback: message.traceback });
    this.pump();
  }

  private boot(stage: string): void {
    this.stopWorker();
    this.options.onEngine({ state: "loading", stage, progress: 0 });
    let worker: WorkerLike;
    try {
      worker = this.options.createWorker();
    } catch (err) {
      // e.g. a sandboxed iframe (opaque origin) may refuse the page's own worker script
      this.fail(
        `Python cannot start in this frame: the browser refused its Web Worker (${err instanceof Error ? err.message : String(err)}).`,
      );
      return;
    }
    this.worker = worker;
    worker.onmessage = (event) => this.receive(worker, event.data);
    worker.onerror = (event) => this.crashed(worker, describe(event));
    worker.onmessageerror = () => this.crashed(worker, "a message from Python could not be read");
    this.arm(this.startTimeoutMs, () => this.fail("Python took too long to start. Check the connection and retry."));
    worker.postMessage(this.options.init);
    this.startHeartbeat();
  }

  private stopWorker(): void {
    this.clearTimer();
    if (this.load && this.loadSent) {
      // A fresh worker starts with the shipped solver: the edit is dropped, not retried.
      this.load.resolve({ ok: false, stopped: this.stopReason || "Python was restarted" });
      this.load = null;
      this.loadSent = false;
    }
    this.stopHeartbeat();
    this.fanChannel.setReady(false);
    if (this.worker) {
      this.worker.onmessage = this.worker.onerror = this.worker.onmessageerror = null;
      this.worker.terminate();
    }
    this.worker = null;
    this.ready = false;
    this.inFlight = null;
    this.lastSent = null;
  }

  private receive(worker: WorkerLike, message: FromWorker): void {
    if (worker !== this.worker) return; // a message from a worker already replaced
    this.pingSentAt = null; // any message shows the worker is alive
    switch (message.type) {
      case "progress":
        this.options.onEngine({ state: "loading", stage: message.stage, progress: message.progress });
        break;
      case "ready":
        this.clearTimer();
        this.ready = true;
        this.options.onEngine({
          state: "ready",
          versions: message.versions,
          startMs: message.startMs,
          fromSnapshot: message.fromSnapshot,
        });
        this.pump();
        this.fanChannel.setReady(true);
        break;
      case "fan-answer":
        this.fanChannel.receive(message);
        break;
      case "pong":
        this.pingSentAt = null;
        break;
      case "failed":
        this.fail(message.message);
        break;
      case "loaded":
        this.loaded(message);
        break;
      case "answer": {
        const asked = this.asked.get(message.id);
        if (asked) {
          this.asked.delete(message.id);
          asked(message.json);
          break;
        }
        if (!this.inFlight || message.id !== this.inFlight.id) return;
        this.clearTimer();
        const { scene } = this.inFlight;
        this.inFlight = null;
        this.options.onResult({ ...decode(message.json), scene, ms: message.ms });
        this.pump();
        break;
      }
    }
  }

  private pump(): void {
    if (!this.ready || this.inFlight || this.loadSent || !this.worker) return;
    if (this.sendLoad()) return;
    if (!this.pending) return;
    const scene = this.pending;
    this.pending = null;
    if (this.lastSent && sameScene(scene, this.lastSent)) return;
    const id = this.nextId++;
    this.inFlight = { id, scene };
    this.lastSent = scene;
    this.arm(this.solveTimeoutMs, () =>
      this.crashed(this.worker, `Python did not answer within ${this.solveTimeoutMs / 1000} s`),
    );
    this.worker.postMessage({ type: "solve", id, scene });
  }

  private crashed(worker: WorkerLike | null, why: string): void {
    if (worker !== this.worker) return;
    const now = Date.now();
    this.restarts = this.restarts.filter((t) => now - t < 60_000);
    if (this.restarts.length >= this.maxRestarts) {
      this.fail(`Python stopped (${why}) and keeps failing after ${this.maxRestarts} restarts.`);
      return;
    }
    this.restarts.push(now);
    this.stopReason = why;
    this.restart(`Python stopped (${why}); restarting…`);
    this.stopReason = "";
  }

  private fail(message: string): void {
    if (this.inFlight && !this.pending) this.pending = this.inFlight.scene;
    this.stopWorker();
    this.options.onEngine({ state: "error", message });
  }

  /** Idle liveness check: a terminated worker sends nothing, so ask it to answer. */
  private startHeartbeat(): void {
    const every = this.options.heartbeatMs ?? 0;
    if (!every) return;
    this.pingSentAt = null;
    this.heartbeat = setInterval(() => {
      // Busy is not dead: a running solve, edited-solver load or fan has its own watchdog.
      if (!this.ready || !this.worker || this.inFlight || this.loadSent || this.fanChannel.busy) return;
      if (this.pingSentAt === null) {
        this.pingSentAt = Date.now();
        this.worker.postMessage({ type: "ping", id: this.pingSentAt });
      } else if (Date.now() - this.pingSentAt > 3 * every) {
        this.crashed(this.worker, "the worker stopped answering");
      }
    }, every);
  }

  private stopHeartbeat(): void {
    if (this.heartbeat !== null) clearInterval(this.heartbeat);
    this.heartbeat = null;
    this.pingSentAt = null;
  }

  private arm(ms: number, onTimeout: () => void): void {
    this.clearTimer();
    this.timer = setTimeout(onTimeout, ms);
  }

  private clearTimer(): void {
    if (this.timer !== null) clearTimeout(this.timer);
    this.timer = null;
  }
}

function decode(json: string): SolverAnswer {
  try {
    return JSON.parse(json) as SolverAnswer;
  } catch {
    return { ok: false, error: "Python's answer was not valid JSON." };
  }
}

function describe(event: ErrorEvent | Event): string {
  return "message" in event && event.message ? event.message : "the worker crashed";
}
