// The RPC core of the solver client: owns the Pyodide worker's life. It boots a worker, reports
// the engine's state, matches each reply to its request by id, stops a request that takes too
// long (the worker is restarted), pings an idle worker so a silent death is noticed, and gives up
// after repeated crashes instead of looping. What to ask, and when, is the channels' business.
import type { EngineState } from "../state/result";
import type { FromWorker, ToWorker, WorkerLike } from "./protocol";

/** A request as a channel writes it: the link adds the id. */
export type Request = ToWorker extends infer M ? (M extends { id: number } ? Omit<M, "id"> : never) : never;
/** A note on a request that still runs. */
export type Progress = Extract<FromWorker, { type: "mesh-voxel-progress" }>;
/** A reply to a request (it carries the request's id). */
export type Reply = Exclude<Extract<FromWorker, { id: number }>, Progress>;

export interface Call {
  /** The worker's reply to this request. */
  onReply(reply: Reply): void;
  /** A request that runs long said how far it got (the call stays open). */
  onProgress?(message: Progress): void;
  /** The worker went away (crash, watchdog, restart) before it replied. */
  onGone(why: string): void;
  /** The request is stopped, and the worker restarted, after this long. */
  timeoutMs: number;
  /** Why, in the engine's words, when it times out. */
  timeoutWhy: string;
}

export interface WorkerLinkOptions {
  createWorker: () => WorkerLike;
  init: Extract<ToWorker, { type: "init" }>;
  onEngine: (state: EngineState) => void;
  /** A (new) worker is ready: send what waits. */
  onReady: () => void;
  /** A reply arrived or a worker went away: something may be sent now. */
  onIdle: () => void;
  /** The worker was stopped (crash, restart, failure): its answers are gone with it. */
  onStopped?: () => void;
  /** Start-up (runtime + numpy + solver) longer than this is reported as an error. */
  startTimeoutMs?: number;
  /** More automatic restarts than this within a minute end in the error state (no loop). */
  maxRestarts?: number;
  /**
   * While idle, ping the worker this often and restart it if a ping is not answered within
   * 3 × this, so a worker that died silently (terminated) is noticed without a request. 0 = off.
   */
  heartbeatMs?: number;
  /** Called with every worker made (test and benchmark hooks reach the worker through it). */
  onWorker?: (worker: WorkerLike) => void;
  /**
   * Talk over a MessageChannel handed to the worker at init, and ignore the worker's global
   * postMessage: code run in the worker (an edited solver) reaches only the global one, so it
   * can neither forge an answer nor hear one. Off for tests with a fake worker.
   */
  privateChannel?: boolean;
}

/**
 * While Python starts, the worker may be busy in one step (compiling, restoring memory) for a
 * while, but never this long without a word: then it is gone (terminated, crashed).
 */
export const START_SILENCE_MS = 30_000;

interface Outstanding extends Call {
  timer: ReturnType<typeof setTimeout>;
}

export class WorkerLink {
  private worker: WorkerLike | null = null;
  private port: MessagePort | null = null;
  private isReady = false;
  private nextId = 1;
  private readonly calls = new Map<number, Outstanding>();
  private startTimer: ReturnType<typeof setTimeout> | null = null;
  private heartbeat: ReturnType<typeof setInterval> | null = null;
  private pingSentAt: number | null = null;
  private restarts: number[] = [];
  private readonly startTimeoutMs: number;
  private readonly maxRestarts: number;

  constructor(private readonly options: WorkerLinkOptions) {
    this.startTimeoutMs = options.startTimeoutMs ?? 120_000;
    this.maxRestarts = options.maxRestarts ?? 3;
  }

  get ready(): boolean {
    return this.isReady && this.worker !== null;
  }

  /** Whether any request waits for its reply. */
  get busy(): boolean {
    return this.calls.size > 0;
  }

  /** Sends a request; false (nothing sent) when no worker is ready. */
  send(request: Request, call: Call, transfer: Transferable[] = []): boolean {
    const worker = this.worker;
    if (!this.ready || !worker) return false;
    const id = this.nextId++;
    const timer = setTimeout(() => this.crashed(worker, call.timeoutWhy), call.timeoutMs);
    this.calls.set(id, { ...call, timer });
    (this.port ?? worker).postMessage({ ...request, id } as ToWorker, transfer);
    return true;
  }

  /** Starts a fresh worker (first start, Retry, a crash, a fresh interpreter for the Python tab). */
  boot(stage: string, why = "Python was restarted"): void {
    this.stopWorker(why);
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
    this.options.onWorker?.(worker);
    worker.onerror = (event) => this.crashed(worker, describe(event));
    worker.onmessageerror = () => this.crashed(worker, "a message from Python could not be read");
    this.startTimer = setTimeout(
      () => this.fail("Python took too long to start. Check the connection and retry."),
      this.startTimeoutMs,
    );
    if (this.options.privateChannel) {
      const channel = new MessageChannel();
      this.port = channel.port1;
      channel.port1.onmessage = (event: MessageEvent<FromWorker>) => this.receive(worker, event.data);
      channel.port1.onmessageerror = () => this.crashed(worker, "a message from Python could not be read");
      worker.onmessage = () => {}; // the worker's global channel: whatever comes on it is not ours
      worker.postMessage({ ...this.options.init, port: channel.port2 }, [channel.port2]);
    } else {
      worker.onmessage = (event) => this.receive(worker, event.data);
      worker.postMessage(this.options.init);
    }
    this.startHeartbeat();
  }

  /** Ends in the error state: the worker is stopped; Retry (boot) starts again. */
  fail(message: string): void {
    this.stopWorker(message);
    this.options.onEngine({ state: "error", message });
  }

  dispose(): void {
    this.stopWorker("the page closed the solver");
  }

  private receive(worker: WorkerLike, message: FromWorker): void {
    if (worker !== this.worker) return; // a message from a worker already replaced
    this.pingSentAt = null; // any message shows the worker is alive
    switch (message.type) {
      case "progress":
        this.options.onEngine({ state: "loading", stage: message.stage, progress: message.progress });
        return;
      case "ready":
        this.clearStartTimer();
        this.isReady = true;
        this.options.onEngine({
          state: "ready",
          versions: message.versions,
          startMs: message.startMs,
          fromSnapshot: message.fromSnapshot,
        });
        this.options.onReady();
        return;
      case "failed":
        this.fail(message.message);
        return;
      case "pong":
        return;
      case "mesh-voxel-progress":
        this.calls.get(message.id)?.onProgress?.(message);
        return;
      default: {
        const call = this.calls.get(message.id);
        if (!call) return; // not asked for (a stale id)
        this.calls.delete(message.id);
        clearTimeout(call.timer);
        call.onReply(message);
        this.options.onIdle();
      }
    }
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
    this.boot(`Python stopped (${why}); restarting…`, why);
  }

  private stopWorker(why: string): void {
    this.clearStartTimer();
    this.stopHeartbeat();
    const gone = [...this.calls.values()];
    this.calls.clear();
    const had = this.worker !== null;
    if (this.port) this.port.onmessage = this.port.onmessageerror = null;
    this.port?.close();
    this.port = null;
    if (this.worker) {
      this.worker.onmessage = this.worker.onerror = this.worker.onmessageerror = null;
      this.worker.terminate();
    }
    this.worker = null;
    this.isReady = false;
    if (had) this.options.onStopped?.();
    for (const call of gone) {
      clearTimeout(call.timer);
      call.onGone(why);
    }
    if (gone.length > 0) this.options.onIdle();
  }

  /** Idle liveness check: a terminated worker sends nothing, so ask it to answer. */
  private startHeartbeat(): void {
    const every = this.options.heartbeatMs ?? 0;
    if (!every) return;
    this.pingSentAt = null;
    this.heartbeat = setInterval(() => {
      // Busy is not dead: every request has its own watchdog.
      if (!this.worker || this.busy) return;
      const limit = this.ready ? 3 * every : Math.max(3 * every, START_SILENCE_MS);
      if (this.pingSentAt === null) {
        this.pingSentAt = Date.now();
        (this.port ?? this.worker).postMessage({ type: "ping", id: this.pingSentAt });
      } else if (Date.now() - this.pingSentAt > limit) {
        this.crashed(
          this.worker,
          this.ready ? "the worker stopped answering" : "the worker stopped answering while Python was starting",
        );
      }
    }, every);
  }

  private stopHeartbeat(): void {
    if (this.heartbeat !== null) clearInterval(this.heartbeat);
    this.heartbeat = null;
    this.pingSentAt = null;
  }

  private clearStartTimer(): void {
    if (this.startTimer !== null) clearTimeout(this.startTimer);
    this.startTimer = null;
  }
}

function describe(event: ErrorEvent | Event): string {
  return "message" in event && event.message ? event.message : "the worker crashed";
}
