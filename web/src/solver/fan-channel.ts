// The ray fan's own channel to the worker, beside the single-scene solves: at most one fan in
// flight, newer requests replace the waiting one (latest wins), so dragging at N = 10,000
// builds no queue. The rays are generated when a request is sent, so a request survives a
// worker restart (it is simply sent again to the new worker).
import { decodeFan, fanRays, type FanResult } from "../state/fan";
import { sameScene, type Scene } from "../state/scene";
import type { FanAnswer, FanRequest } from "./protocol";

export interface FanJob {
  scene: Scene;
  count: number;
}

export interface FanChannelOptions {
  send: (message: FanRequest, transfer: Transferable[]) => void;
  onResult: (result: FanResult) => void;
  onError: (job: FanJob, message: string) => void;
  /** The worker took longer than timeoutMs: the client restarts it. */
  onTimeout: (why: string) => void;
  timeoutMs: number;
}

export class FanChannel {
  private ready = false;
  private nextId = 1;
  private pending: FanJob | null = null;
  private inFlight: { id: number; job: FanJob } | null = null;
  private lastSent: FanJob | null = null;
  private timer: ReturnType<typeof setTimeout> | null = null;

  constructor(private readonly options: FanChannelOptions) {}

  request(job: FanJob): void {
    this.pending = job;
    this.pump();
  }

  /** Nothing more to send (the page left fan mode). */
  cancel(): void {
    this.pending = null;
  }

  get busy(): boolean {
    return this.inFlight !== null;
  }

  /** The worker became ready (send what waits) or went away (keep the unanswered request). */
  setReady(ready: boolean): void {
    if (!ready) {
      if (this.inFlight && !this.pending) this.pending = this.inFlight.job;
      this.inFlight = null;
      this.lastSent = null;
      this.clearTimer();
    }
    this.ready = ready;
    this.pump();
  }

  receive(answer: FanAnswer): void {
    if (!this.inFlight || answer.id !== this.inFlight.id) return;
    this.clearTimer();
    const { job } = this.inFlight;
    this.inFlight = null;
    if (answer.buffer) {
      try {
        this.options.onResult(decodeFan(answer.buffer, answer.count, job.scene, answer.ms));
      } catch (err) {
        this.options.onError(job, String(err));
      }
    } else this.options.onError(job, answer.error ?? "Python could not solve the fan");
    this.pump();
  }

  private pump(): void {
    if (!this.ready || this.inFlight || !this.pending) return;
    const job = this.pending;
    this.pending = null;
    if (this.lastSent && this.lastSent.count === job.count && sameScene(this.lastSent.scene, job.scene)) return;
    const id = this.nextId++;
    this.inFlight = { id, job };
    this.lastSent = job;
    const directions = fanRays(job.scene, job.count);
    const ms = this.options.timeoutMs;
    this.timer = setTimeout(() => this.options.onTimeout(`the ray fan took longer than ${ms / 1000} s`), ms);
    this.options.send({ type: "fan", id, scene: job.scene, directions }, [directions.buffer]);
  }

  private clearTimer(): void {
    if (this.timer !== null) clearTimeout(this.timer);
    this.timer = null;
  }
}
