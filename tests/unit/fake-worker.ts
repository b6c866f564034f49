// A stand-in for the solver's Web Worker: records what the client sent; a test answers by hand.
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
