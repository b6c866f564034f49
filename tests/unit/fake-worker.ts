// A stand-in for the solver's Web Worker: records what the client sent; a test answers by hand.
import { SolverClient, type SolverClientOptions } from "../../web/src/solver/client";
import type { FromWorker, ToWorker, WorkerLike } from "../../web/src/solver/protocol";
import { DEFAULT_SCENE, type Scene } from "../../web/src/state/scene";

export class FakeWorker implements WorkerLike {
  sent: ToWorker[] = [];
  transfers: Transferable[][] = [];
  terminated = false;
  onmessage: ((event: MessageEvent<FromWorker>) => void) | null = null;
  onerror: ((event: ErrorEvent | Event) => void) | null = null;
  onmessageerror: ((event: MessageEvent) => void) | null = null;
  postMessage(message: ToWorker, transfer: Transferable[] = []): void {
    this.sent.push(message);
    this.transfers.push(transfer);
  }
  terminate(): void {
    this.terminated = true;
  }
  emit(message: FromWorker): void {
    this.onmessage?.({ data: message } as MessageEvent<FromWorker>);
  }
  /** Every message of one type the client sent, oldest first. */
  of<T extends ToWorker["type"]>(type: T): Extract<ToWorker, { type: T }>[] {
    return this.sent.filter((m): m is Extract<ToWorker, { type: T }> => m.type === type);
  }
  last<T extends ToWorker["type"]>(type: T): Extract<ToWorker, { type: T }> {
    return this.of(type).at(-1)!;
  }
}

/** A scene that differs from the default by P's x, so tests can tell scenes apart. */
export const at = (x: number): Scene => ({ ...DEFAULT_SCENE, P: [x, 0, 1] });

/**
 * A client whose every worker is a new `Fake` (the last one is `worker()`); `options` add to or
 * replace the defaults. `ready()` lets the current worker say Python has started.
 */
export function fakeClient<W extends FakeWorker>(Fake: new () => W, options: Partial<SolverClientOptions> = {}) {
  const workers: W[] = [];
  const client = new SolverClient({
    createWorker: () => {
      workers.push(new Fake());
      return workers.at(-1)!;
    },
    init: { type: "init", indexURL: "http://x/pyodide/", sources: [] },
    onEngine: () => {},
    onResult: () => {},
    ...options,
  });
  const worker = () => workers.at(-1)!;
  const ready = (versions: Record<string, string> = {}) =>
    worker().emit({ type: "ready", versions, startMs: 1, fromSnapshot: false });
  return { client, workers, worker, ready };
}
