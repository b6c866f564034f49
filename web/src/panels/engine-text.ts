// The engine's life cycle in words for the top bar. Pure, so it is unit-tested.
import type { EngineState } from "../state/result";
import { formatNumber } from "../state/format";

export interface EngineView {
  state: EngineState["state"];
  /** The sentence shown (and announced): the stage, the versions, or the error. */
  text: string;
  /** "40%" while loading, else "". */
  percent: string;
  /** 0..1 while loading, else null. */
  progress: number | null;
}

export function engineView(engine: EngineState): EngineView {
  switch (engine.state) {
    case "loading": {
      const p = Number.isFinite(engine.progress) ? Math.min(1, Math.max(0, engine.progress)) : 0;
      return { state: "loading", text: engine.stage, percent: `${formatNumber(Math.round(p * 100))}%`, progress: p };
    }
    case "ready": {
      // Python and numpy are what a student cares about; the rest goes in the tooltip.
      const { python, numpy } = engine.versions;
      const parts = [python ? `Python ${python} ready` : "Python ready"];
      if (numpy) parts.push(`numpy ${numpy}`);
      parts.push(`${formatNumber(engine.startMs / 1000, 2)} s`);
      return { state: "ready", text: parts.join(" · "), percent: "", progress: null };
    }
    case "error":
      return { state: "error", text: `Python failed to load: ${engine.message}`, percent: "", progress: null };
  }
}
