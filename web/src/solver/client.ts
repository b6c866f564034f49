// The main thread's side of the solver: one worker link (boot, restarts, watchdogs, heartbeat)
// and two "latest wins" channels over it, the single solve and the ray fan, plus the Python
// tab's edited solver files, which go out one at a time while the solves wait.
import type { EngineState, Result, SolverAnswer } from "../state/result";
import { sameScene, type Scene } from "../state/scene";
import { decodeFan, fanRays, type FanResult } from "../state/fan";
import { LatestWins, type LatestWinsOptions } from "./latest-wins";
import type { ToWorker, WorkerLike } from "./protocol";
import { WorkerLink, type Reply, type Request } from "./worker-link";

export interface SolverClientOptions {
  createWorker: () => WorkerLike;
  init: Extract<ToWorker, { type: "init" }>;
  onEngine: (state: EngineState) => void;
  onResult: (result: Result) => void;
  /** A solve that takes longer than this is stopped and the worker restarted. */
  solveTimeoutMs?: number;
  /**
   * Edited files (import them, then solve once) taking longer than this are stopped likewise:
   * longer than a solve, since an edit that imports more of numpy unpacks its files first.
   */
  loadTimeoutMs?: number;
  /** Start-up (runtime + numpy + solver) longer than this is reported as an error. */
  startTimeoutMs?: number;
  /** More automatic restarts than this within a minute end in the error state (no loop). */
  maxRestarts?: number;
  /** Ray fans (mode=fan): answers and refusals. */
  onFan?: (result: FanResult) => void;
  onFanError?: (job: FanJob, message: string) => void;
  fanTimeoutMs?: number;
  /** See WorkerLinkOptions.heartbeatMs. */
  heartbeatMs?: number;
  /** Every worker made (the test hooks' way to a worker). */
  onWorker?: (worker: WorkerLike) => void;
  /** See WorkerLinkOptions.privateChannel (the page sets it; fake workers in tests do not). */
  privateChannel?: boolean;
}

export interface FanJob {
  scene: Scene;
  count: number;
  /** The cone half-angle in degrees (null: fitted to the triangle). */
  cone: number | null;
}

/** How a request to run edited solver files ended. */
export type LoadOutcome =
  | { ok: true }
  /** Python refused the files (syntax or runtime error); the last good solver keeps running. */
  | { ok: false; traceback: string }
  /** The worker was stopped (too slow, or crashed) and restarted with the shipped solver. */
  | { ok: false; stopped: string };

interface LoadRequest {
  files: Record<string, string>;
  scene: Scene;
  resolve: (outcome: LoadOutcome) => void;
  sent: boolean;
}

export class SolverClient {
  readonly link: WorkerLink;
  private readonly solves: LatestWins<Scene>;
  private readonly fans: LatestWins<FanJob>;
  private load: LoadRequest | null = null;
  /** Channels added by other features (solid mode): pumped and told of restarts like these. */
  private readonly extra: LatestWins<never>[] = [];
  /** What the current worker runs: a fresh worker always runs the shipped solver. */
  private running: "shipped" | "edited" = "shipped";
  private fresh: ((outcome: LoadOutcome) => void) | null = null;
  private readonly solveTimeoutMs: number;
  private readonly loadTimeoutMs: number;

  constructor(options: SolverClientOptions) {
    this.solveTimeoutMs = options.solveTimeoutMs ?? 5000;
    this.loadTimeoutMs = options.loadTimeoutMs ?? 15_000;
    const fanTimeoutMs = options.fanTimeoutMs ?? 15_000;
    this.link = new WorkerLink({
      createWorker: options.createWorker,
      init: options.init,
      onEngine: (state) => {
        if (state.state === "error") this.settleFresh({ ok: false, stopped: state.message });
        options.onEngine(state);
      },
      onReady: () => {
        this.settleFresh({ ok: true });
        this.pump();
      },
      onIdle: () => this.pump(),
      onStopped: () => {
        this.running = "shipped";
        this.solves.workerStopped(true); // the next worker may run another solver: solve again
        this.fans.workerStopped(false);
        for (const channel of this.extra) channel.workerStopped(true); // a new worker holds no mesh
      },
      startTimeoutMs: options.startTimeoutMs,
      maxRestarts: options.maxRestarts,
      heartbeatMs: options.heartbeatMs,
      onWorker: options.onWorker,
      privateChannel: options.privateChannel,
    });
    this.solves = new LatestWins<Scene>({
      link: this.link,
      same: sameScene,
      request: (scene) => ({ request: { type: "solve", scene } }),
      onReply: (scene, reply) => {
        if (reply.type === "answer")
          options.onResult({ ...decode(reply.json), scene, ms: reply.ms, solver: this.running });
      },
      timeoutMs: this.solveTimeoutMs,
      timeoutWhy: `Python did not answer within ${this.solveTimeoutMs / 1000} s`,
    });
    this.fans = new LatestWins<FanJob>({
      link: this.link,
      same: (a, b) => a.count === b.count && a.cone === b.cone && sameScene(a.scene, b.scene),
      // The rays are made when the request is sent, so a request survives a worker restart.
      request: (job) => {
        const directions = fanRays(job.scene, job.count, job.cone);
        return { request: { type: "fan", scene: job.scene, directions }, transfer: [directions.buffer] };
      },
      onReply: (job, reply) => {
        if (reply.type !== "fan-answer") return;
        if (!reply.buffer) return options.onFanError?.(job, reply.error ?? "Python could not solve the fan");
        try {
          options.onFan?.(decodeFan(reply.buffer, reply.count, job.scene, reply.ms, job.cone));
        } catch (err) {
          options.onFanError?.(job, String(err));
        }
      },
      timeoutMs: fanTimeoutMs,
      timeoutWhy: `the ray fan took longer than ${fanTimeoutMs / 1000} s`,
    });
    this.link.boot("Loading Python (Pyodide) and numpy…");
  }

  /** Ask for the answer to `scene`. Cheap to call on every pointer move. */
  solve(scene: Scene): void {
    this.solves.request(scene);
  }

  /** Ask for a ray fan (latest wins, independent of single solves); null: fan mode ended. */
  fan(job: FanJob | null): void {
    if (job) this.fans.request(job);
    else this.fans.cancel();
  }

  /** A latest-wins channel of another feature over this link (solid mode's mesh, crossings, voxels). */
  channel<Job>(options: Omit<LatestWinsOptions<Job>, "link">): LatestWins<Job> {
    const channel = new LatestWins<Job>({ ...options, link: this.link });
    this.extra.push(channel as unknown as LatestWins<never>);
    return channel;
  }

  /** Start a fresh worker (the Retry button); the latest scene is solved again. */
  restart(stage = "Restarting Python…"): void {
    this.link.boot(stage);
  }

  /**
   * A fresh interpreter with the shipped solver (the Python tab's Reset): a new worker, so
   * nothing an edit did to Python (patched modules, timers, memory) survives. Resolves once the
   * new worker is ready.
   */
  freshStart(): Promise<LoadOutcome> {
    this.load?.resolve({ ok: false, stopped: "replaced by Reset" });
    this.load = null;
    this.solves.hold(false);
    this.settleFresh({ ok: false, stopped: "replaced by a newer Reset" });
    return new Promise((resolve) => {
      this.fresh = resolve;
      this.link.boot("Starting a fresh Python with the shipped solver…", "Python was reset");
    });
  }

  /**
   * Run edited solver files instead of the current ones (the Python tab). They are tried on
   * `scene` first; a watchdog stops a solver that never returns (the worker restarts with the
   * shipped solver). On success the latest scene is solved again with the new solver.
   */
  loadSolver(files: Record<string, string>, scene: Scene): Promise<LoadOutcome> {
    this.load?.resolve({ ok: false, stopped: "replaced by a newer edit" });
    return new Promise((resolve) => {
      this.load = { files, scene, resolve, sent: false };
      this.solves.hold(true);
      this.pump();
    });
  }

  /** One request outside the channels (a cancel; test and benchmark hooks: many scenes back to back). */
  call(request: Request, timeoutMs = this.solveTimeoutMs): Promise<Reply> {
    return new Promise((resolve, reject) => {
      const sent = this.link.send(request, {
        timeoutMs,
        timeoutWhy: `Python did not answer within ${timeoutMs / 1000} s`,
        onReply: resolve,
        onGone: (why) => reject(new Error(why)),
      });
      if (!sent) reject(new Error("Python is not ready"));
    });
  }

  dispose(): void {
    this.link.dispose();
  }

  private pump(): void {
    this.sendLoad();
    this.solves.pump();
    this.fans.pump();
    for (const channel of this.extra) channel.pump();
  }

  /** Edited files go out once no solve is in flight; solves wait until they are answered. */
  private sendLoad(): void {
    const load = this.load;
    if (!load || load.sent || this.solves.busy || !this.link.ready) return;
    load.sent = true;
    const done = (outcome: LoadOutcome) => {
      if (this.load !== load) return;
      this.load = null;
      this.solves.hold(false);
      if (outcome.ok) {
        this.running = "edited";
        this.solves.again(); // the same scene, answered by the new solver
      }
      load.resolve(outcome);
    };
    this.link.send(
      { type: "load", files: load.files, scene: load.scene },
      {
        timeoutMs: this.loadTimeoutMs,
        timeoutWhy: `the solver did not return within ${this.loadTimeoutMs / 1000} s`,
        onReply: (reply) => {
          if (reply.type === "loaded") done(reply.ok ? { ok: true } : { ok: false, traceback: reply.traceback });
        },
        // A fresh worker starts with the shipped solver: the edit is dropped, not retried.
        onGone: (why) => done({ ok: false, stopped: why }),
      },
    );
  }

  private settleFresh(outcome: LoadOutcome): void {
    const resolve = this.fresh;
    this.fresh = null;
    resolve?.(outcome);
  }
}

/**
 * Python's answer, checked for the shape the panels read: an edited solver may answer anything,
 * and that must show an error, not throw inside a panel.
 */
export function decode(json: string): SolverAnswer {
  let answer: unknown;
  try {
    answer = JSON.parse(json);
  } catch {
    return { ok: false, error: "Python's answer was not valid JSON." };
  }
  const isObject = (x: unknown): x is Record<string, unknown> => typeof x === "object" && x !== null;
  if (!isObject(answer)) return { ok: false, error: "Python's answer was not an object." };
  if (answer.ok === false) return { ok: false, error: String(answer.error ?? "Python could not solve it") };
  const { intersect, closest } = answer;
  const shaped =
    answer.ok === true &&
    isObject(intersect) &&
    ["inside", "outside", "parallel", "degenerate"].includes(String(intersect.status)) &&
    Array.isArray(intersect.matrix) &&
    Array.isArray(intersect.e12) &&
    Array.isArray(intersect.e13) &&
    Array.isArray(intersect.normal) &&
    isObject(closest) &&
    typeof closest.status === "string";
  return shaped
    ? (answer as SolverAnswer)
    : { ok: false, error: "Python's answer did not have the shape raytri.web.solve gives (an edited solver?)." };
}
