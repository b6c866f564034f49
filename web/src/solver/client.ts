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

export class SolverClient {
  private worker: WorkerLike | null = null;
  private ready = false;
  private nextId = 1;
  private inFlight: InFlight | null = null;
  private pending: Scene | null = null;
  private lastSent: Scene | null = null;
  private timer: ReturnType<typeof setTimeout> | null = null;
  private restarts: number[] = [];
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
    if (this.inFlight && !this.pending) this.pending = this.inFlight.scene;
    this.boot(stage);
  }

  dispose(): void {
    this.stopWorker();
  }

  private boot(stage: string): void {
    this.stopWorker();
    this.options.onEngine({ state: "loading", stage, progress: 0 });
    const worker = this.options.createWorker();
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
    switch (message.type) {
      case "progress":
        this.options.onEngine({ state: "loading", stage: message.stage, progress: message.progress });
        break;
      case "ready":
        this.clearTimer();
        this.ready = true;
        this.options.onEngine({ state: "ready", versions: message.versions, startMs: message.startMs });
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
    if (!this.ready || this.inFlight || !this.pending || !this.worker) return;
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
    this.restart(`Python stopped (${why}); restarting…`);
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
      if (!this.ready || !this.worker || this.inFlight || this.fanChannel.busy) return;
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
