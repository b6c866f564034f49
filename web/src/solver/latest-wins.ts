// A "latest wins" channel over the worker link: at most one request in flight; while it runs,
// newer jobs replace the waiting one, so a drag storm builds no queue and the last job always
// wins. A job that was in flight when the worker went away is sent again to the next worker.
// The single solve and the ray fan are two of these.
import type { Progress, Reply, Request, WorkerLink } from "./worker-link";

export interface LatestWinsOptions<Job> {
  link: WorkerLink;
  /** Two jobs with the same answer: the second is not sent. */
  same(a: Job, b: Job): boolean;
  /** The request for a job (made when it is sent, so it can carry transferred buffers). */
  request(job: Job): { request: Request; transfer?: Transferable[] };
  onReply(job: Job, reply: Reply): void;
  /** How far the job in flight got (long requests only). */
  onProgress?(job: Job, message: Progress): void;
  timeoutMs: number;
  timeoutWhy: string;
}

export class LatestWins<Job> {
  private pending: Job | null = null;
  private inFlight: Job | null = null;
  private lastSent: Job | null = null;
  private held = false;

  constructor(private readonly options: LatestWinsOptions<Job>) {}

  /** Ask for `job`; cheap to call on every pointer move. */
  request(job: Job): void {
    this.pending = job;
    this.pump();
  }

  /** Nothing more to send (the page left the mode this channel serves). */
  cancel(): void {
    this.pending = null;
    this.lastSent = null;
  }

  get busy(): boolean {
    return this.inFlight !== null;
  }

  /** Send the latest job again even if unchanged (a new solver now answers it). */
  again(): void {
    this.pending ??= this.inFlight ?? this.lastSent;
    this.lastSent = null;
    this.pump();
  }

  /** While held, nothing is sent (an edited solver is being loaded). */
  hold(held: boolean): void {
    this.held = held;
    this.pump();
  }

  pump(): void {
    const { link } = this.options;
    if (this.held || this.inFlight !== null || this.pending === null || !link.ready) return;
    const job = this.pending;
    this.pending = null;
    if (this.lastSent !== null && this.options.same(job, this.lastSent)) return;
    const { request, transfer } = this.options.request(job);
    this.inFlight = job;
    this.lastSent = job;
    link.send(
      request,
      {
        timeoutMs: this.options.timeoutMs,
        timeoutWhy: this.options.timeoutWhy,
        onReply: (reply) => {
          if (this.inFlight === job) this.inFlight = null;
          this.options.onReply(job, reply);
        },
        onProgress: (message) => this.options.onProgress?.(job, message),
        onGone: () => {
          if (this.inFlight !== job) return;
          this.inFlight = null;
          this.pending ??= job;
          this.lastSent = null;
        },
      },
      transfer,
    );
  }

  /**
   * The worker went away. With `again`, the job answered last is asked again of the next worker
   * (it may run another solver); without, only a job that was never answered is.
   */
  workerStopped(again: boolean): void {
    if (again && this.lastSent !== null) this.pending ??= this.lastSent;
    this.lastSent = null;
  }
}
