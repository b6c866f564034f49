// Test and benchmark hooks: window.__raytri (the store and actions, the view's projection, the
// solver's raw calls, the embedding bridge's counts, KaTeX's work counts, the Python tab's
// files, a three.js baseline). Present only when the page is opened with the explicit flag
// window.__raytriHooks = true set before it loads (Playwright's addInitScript does it for the
// tests and the benchmark); a student's page has no such global.
import type { App } from "../state/actions";
import type { SolverClient } from "../solver/client";
import type { WorkerLike } from "../solver/protocol";
import type { Scene } from "../state/scene";

export const hooksWanted = (): boolean => (window as { __raytriHooks?: unknown }).__raytriHooks === true;

export interface Hooks {
  /** Fills in a part of the page as it is mounted (view, embed, python, tex, …). */
  add(parts: Record<string, unknown>): void;
  /** Every worker the solver makes (so a test can end one the way a crash would). */
  onWorker(worker: WorkerLike): void;
}

export function installHooks(app: App, solver: () => SolverClient | null): Hooks {
  let worker: WorkerLike | null = null;
  const hook: Record<string, unknown> = {
    store: app.store,
    actions: app.actions,
    solver: {
      /** One solve outside the coalescing pipeline; resolves with Python's JSON answer. */
      async ask(scene: Scene): Promise<string> {
        const reply = await solver()!.call({ type: "solve", scene });
        return reply.type === "answer" ? reply.json : "";
      },
      /** Ends the worker the way a crash would, without telling the client. */
      killWorkerForTest: () => worker?.terminate(),
      /** Runs edited solver files, as the Python tab's Run does. */
      loadSolver: (files: Record<string, string>, scene: Scene) => solver()!.loadSolver(files, scene),
    },
  };
  Object.assign(window, { __raytri: hook });
  const tex = { renders: 0, patched: 0, skipped: 0, ms: 0 };
  hook.tex = tex;
  void import("../ui/katex-block").then(({ observeTex }) =>
    observeTex((work, ms) => {
      if (work === "rendered") tex.renders++;
      else tex[work]++;
      tex.ms += ms;
    }),
  );
  void import("./js-baseline").then(({ threeRaysPerSecond }) => (hook.bench = { threeRaysPerSecond }));
  return {
    add: (parts) => Object.assign(hook, parts),
    onWorker: (w) => (worker = w),
  };
}
