// The one way in. Every change to the scene, the settings or what Python answered goes through
// these named actions: each validates its input once (state/scene.ts's checkVec3 rule), knows
// where it came from and enforces the page's locks there, and derives the walkthrough's mode
// from its step in one place. Everything else reads the Store's signals.
import { batch, computed, effect, signal } from "@preact/signals-core";
import type { FanResult } from "./fan";
import type { ParsedHash } from "./hash";
import { EMPTY_HISTORY, record, redo as redoStep, undo as undoStep, type History } from "./history";
import { isLocked } from "./lock";
import {
  EMPTY_EXERCISE,
  expectedGuess,
  GUESSES,
  gradeOf,
  parseScore,
  questionCount,
  type ExerciseState,
  type Guess,
} from "./exercise";
import type { EngineState, Result } from "./result";
import { checkScenePatch, HANDLE_NAMES, sameScene, sameVec3, type HandleName, type Scene, type Vec3 } from "./scene";
import {
  MAX_CONE,
  MAX_RAYS,
  MESHES,
  sameSettings,
  type MeshName,
  type Mode,
  type Settings,
  type Theme,
} from "./settings";
import {
  EMPTY_SOLID,
  type CrossingsAnswer,
  type MeshClosestAnswer,
  type MeshData,
  type SolidState,
  type VoxelGrid,
} from "./solid";
import { clampStep, STEP_MODES } from "./steps";
import type { HistoryView, Store } from "./store";

/**
 * Who asks for a change. "user": the student (drag, keys, typing, buttons) — locked handles
 * are refused. "link": a link pasted or a back/forward — locked handles keep their values.
 * "page": the embedding page (raytri:set), which chose the locks and may move locked handles.
 */
export type Source = "user" | "link" | "page";

export type Outcome = { ok: true } | { ok: false; reason: string };

/** A case of the gallery, as the actions need it. */
export interface CaseScene {
  name: string;
  title: string;
  mode: Exclude<Mode, "fan" | "solid">;
  scene: Scene;
}

export interface Actions {
  /** Sets one handle's value (for r: the direction). A drag, the arrow keys, the (u, v) dot. */
  setHandle(name: HandleName, value: unknown, source?: Source, say?: boolean): Outcome;
  /** Sets some or all handles at once: typed coordinates, the embedding page, a link. */
  setScene(patch: unknown, source?: Source): Outcome;
  /** One typed coordinate (or a whole typed handle): like setHandle, and the view frames it. */
  typeHandle(name: HandleName, value: unknown): Outcome;
  swapV2V3(): Outcome;
  /** Opens a case; the walkthrough closes unless `keepStep` (a step that shows its own examples). */
  openCase(c: CaseScene, keepStep?: boolean): Outcome;
  /** A new hidden scene for the exercise (ray mode, walkthrough closed). */
  dealExercise(scene: Scene): Outcome;
  /**
   * The student's answer to the exercise's question: judged here against Python's answer for the
   * scene on screen, and counted. Refused while Python has not answered that scene, or when the
   * set (questions=N) is already complete.
   */
  answerExercise(guess: Guess, estimate?: { u: number; v: number } | null): Outcome;
  /** A score kept from earlier in this session (sessionStorage), if it is one and fits the set. */
  resumeExercise(saved: unknown): Outcome;
  /** A link that arrived after start (a pasted hash, back/forward). */
  applyLink(parsed: ParsedHash): void;
  setMode(mode: Mode): void;
  /** Opens the walkthrough at step n (clamped) with that step's mode. */
  goToStep(n: number): void;
  closeWalkthrough(): void;
  /** The walkthrough shows every panel (true) or each panel from the step that introduces it. */
  showEverything(on: boolean): void;
  setRays(n: unknown): Outcome;
  /** The fan's cone half-angle in whole degrees (1 … 85), or null to fit it to the triangle. */
  setCone(degrees: unknown): Outcome;
  togglePresent(): void;
  setTheme(theme: Theme | null): void;
  /** A drag of `name` begins; refused (with a notice) when the handle is locked. */
  startDrag(name: HandleName): Outcome;
  endDrag(): void;
  /** Ends the drag and puts the handle back where it was when the drag began (Escape). */
  cancelDrag(): void;
  notify(message: string): void;
  dismissNotices(): void;
  // What the solver client reports.
  setEngine(state: EngineState): void;
  receiveResult(result: Result): void;
  receiveFan(fan: FanResult | null): void;
  // Solid mode (mode=solid).
  /** Chooses the solid's mesh (mesh=… in the link); "file" is set by loading the user's STL. */
  setMesh(mesh: unknown): Outcome;
  /** A mesh is being loaded (the built-in's name, or the file's). */
  loadingMesh(what: string): void;
  /** Python holds this mesh now (mesh=file for the user's own). */
  receiveMesh(mesh: MeshData): void;
  /** Python refused a mesh: the one on screen stays, and the message says why. */
  meshFailed(error: string): void;
  receiveCrossings(answer: CrossingsAnswer | null): void;
  /** A voxel grid of n cells per axis was asked for (null: none is being made). */
  voxelizing(n: number | null): void;
  receiveVoxels(grid: VoxelGrid | null): void;
  /** How far the voxel grid being made got (done of total x rows). */
  voxelProgress(done: number, total: number): void;
  /** The voxelization stopped at the user's request: the grid before it stays. */
  voxelsCancelled(): void;
  /** Draws only the cells with z index below k (null: every cell). */
  setVoxelSlice(k: unknown): Outcome;
  receiveClosest(answer: MeshClosestAnswer | null): void;
  /** Count like a naive inclusive test (both triangles of a shared edge). */
  setNaive(naive: boolean): void;
  // Undo history of the scene (a drag is one step; cases and links bring their mode back too).
  /** Back one step; locked handles stay where they are. Refused (quietly) during a drag. */
  undo(): Outcome;
  redo(): Outcome;
  /** Back to the scene the page was opened with (its link's, else the default); undoable. */
  resetScene(): Outcome;
}

export interface App {
  store: Store;
  actions: Actions;
  dispose(): void;
}

/** How long an answer may trail the scene before the panels say "updating". */
export const LATE_MS = 150;

const MAX_NOTICES = 6;

/**
 * One entry of the undo history: the scene before a change, what the change was (for the
 * buttons' titles), and for a case or a link also the mode and case name it replaced.
 */
interface Snapshot {
  scene: Scene;
  what: string;
  view?: { mode: Mode; preset: string | null };
}

/** The settings with the walkthrough at `step` (null: closed): the step brings its mode along. */
export function withStep(settings: Settings, step: number | null): Settings {
  if (step === null) return settings.step === null ? settings : { ...settings, step: null };
  const n = clampStep(step);
  const mode = settings.mode === "fan" ? "fan" : STEP_MODES[n]!;
  return settings.step === n && settings.mode === mode ? settings : { ...settings, step: n, mode };
}

const capital = (s: string): string => s.charAt(0).toUpperCase() + s.slice(1);

const listNames = (names: readonly string[]): string =>
  names.length === 1 ? names[0]! : `${names.slice(0, -1).join(", ")} and ${names[names.length - 1]}`;

export function createApp(initial: Pick<ParsedHash, "scene" | "settings" | "problems">, lateMs = LATE_MS): App {
  const scene = signal<Scene>(initial.scene);
  const settings = signal<Settings>(withStep(initial.settings, initial.settings.step));
  const result = signal<Result | null>(null);
  const engine = signal<EngineState>({ state: "loading", stage: "Starting Python…", progress: 0 });
  const notices = signal<readonly string[]>(initial.problems);
  const dragging = signal<HandleName | null>(null);
  const fan = signal<FanResult | null>(null);
  const late = signal(false);
  const solid = signal<SolidState>(EMPTY_SOLID);
  const patchSolid = (patch: Partial<SolidState>) => (solid.value = { ...solid.peek(), ...patch });
  const sceneArrivals = signal(0);
  const exercise = signal<ExerciseState>(EMPTY_EXERCISE);
  const current = computed(() => result.value !== null && sameScene(result.value.scene, scene.value));
  const fanCurrent = computed(
    () =>
      fan.value !== null &&
      sameScene(fan.value.scene, scene.value) &&
      fan.value.count === settings.value.rays &&
      fan.value.cone === settings.value.cone,
  );
  let dragStart: Scene | null = null;
  const history = signal<History<Snapshot>>(EMPTY_HISTORY);
  /** What "Reset scene" goes back to: the scene the page was opened with. */
  const opened = initial.scene;
  const openedPreset = initial.settings.preset;
  const historyView = computed<HistoryView>(() => ({
    undo: history.value.past.at(-1)?.what ?? null,
    redo: history.value.future.at(-1)?.what ?? null,
    resettable: HANDLE_NAMES.some(
      (name) => !isLocked(settings.value, name) && !sameVec3(opened[name], scene.value[name]),
    ),
  }));

  const writeSettings = (next: Settings) => {
    if (!sameSettings(next, settings.peek())) settings.value = next;
  };
  const refuse = (reason: string, say = true): Outcome => {
    if (say) actions.notify(reason);
    return { ok: false, reason };
  };

  function apply(patch: unknown, source: Source, what: string, say = source !== "page"): Outcome {
    const checked = checkScenePatch(patch);
    if (typeof checked === "string") return refuse(`${capital(what)} was refused: ${checked}.`, say);
    const before = scene.peek();
    const locked = (Object.keys(checked) as HandleName[]).filter(
      (name) => source !== "page" && isLocked(settings.peek(), name) && !sameVec3(checked[name]!, before[name]),
    );
    if (locked.length > 0 && source === "user")
      return refuse(
        `${listNames(locked)} ${locked.length === 1 ? "is" : "are"} fixed by this page: ${what} was not applied.`,
        say,
      );
    if (locked.length > 0) {
      for (const name of locked) delete checked[name];
      actions.notify(`${listNames(locked)} ${locked.length === 1 ? "is" : "are"} fixed by this page: kept as it was.`);
    }
    const next = { ...before, ...checked };
    if (!sameScene(next, before)) scene.value = next;
    return { ok: true };
  }
  // A scene from outside a drag (a case, typing, a link, the page): the view frames it.
  const arrived = (outcome: Outcome): Outcome => {
    if (outcome.ok) sceneArrivals.value = sceneArrivals.peek() + 1;
    return outcome;
  };

  // The undo history. Every change of the scene from outside a drag records the state before
  // it (a drag records once, when it ends); `view` also keeps the mode and case name.
  const snapshot = (what: string, view: boolean): Snapshot => {
    const s = settings.peek();
    return view
      ? { scene: scene.peek(), what, view: { mode: s.mode, preset: s.preset } }
      : { scene: scene.peek(), what };
  };
  const differs = (entry: Snapshot): boolean => {
    const s = settings.peek();
    return (
      !sameScene(entry.scene, scene.peek()) ||
      (entry.view !== undefined && (entry.view.mode !== s.mode || entry.view.preset !== s.preset))
    );
  };
  function recorded<T>(what: string, view: boolean, run: () => T, group?: string): T {
    if (dragging.peek() !== null) return run();
    const before = snapshot(what, view);
    const out = batch(run);
    if (differs(before))
      history.value = record(history.peek(), before, group === undefined ? {} : { group, at: Date.now() });
    return out;
  }
  /** The entry with the locked handles at their current values: no undo moves what the page fixed. */
  const unlocked = (entry: Snapshot): Snapshot => {
    const now = scene.peek();
    const kept = { ...entry.scene } as Record<HandleName, Vec3>;
    for (const name of HANDLE_NAMES) if (isLocked(settings.peek(), name)) kept[name] = now[name];
    return { ...entry, scene: kept };
  };
  function restore(entry: Snapshot): void {
    if (!sameScene(entry.scene, scene.peek())) {
      scene.value = entry.scene;
      sceneArrivals.value = sceneArrivals.peek() + 1;
    }
    const s = settings.peek();
    // An open walkthrough keeps its step's mode; the case's name comes back either way.
    if (entry.view)
      writeSettings({ ...s, preset: entry.view.preset, mode: s.step === null ? entry.view.mode : s.mode });
  }
  function travel(step: typeof undoStep, refusal: string): Outcome {
    if (dragging.peek() !== null) return { ok: false, reason: "A drag is under way." };
    let h = history.peek();
    for (;;) {
      const taken = step(h, (entry) => snapshot(entry.what, entry.view !== undefined));
      if (taken === null) {
        history.value = h;
        return { ok: false, reason: refusal };
      }
      const entry = unlocked(taken.entry);
      if (differs(entry)) {
        batch(() => {
          history.value = taken.history;
          restore(entry);
        });
        return { ok: true };
      }
      // Nothing but locked handles would change: drop the step (and its mirror) and go on.
      h =
        step === undoStep
          ? { ...taken.history, future: taken.history.future.slice(0, -1) }
          : { ...taken.history, past: taken.history.past.slice(0, -1) };
    }
  }

  const actions: Actions = {
    setHandle: (name, value, source = "user", say) =>
      recorded(`moving ${name}`, false, () => apply({ [name]: value }, source, `moving ${name}`, say), `key:${name}`),
    setScene: (patch, source = "user") => {
      const what = source === "page" ? "the page's scene" : "the scene";
      return recorded(what, false, () => arrived(apply(patch, source, what)));
    },
    typeHandle: (name, value) =>
      recorded(`typing ${name}`, false, () => arrived(apply({ [name]: value }, "user", `moving ${name}`, false))),
    swapV2V3() {
      const s = scene.peek();
      return recorded("swapping v2 and v3", false, () => apply({ v2: s.v3, v3: s.v2 }, "user", "swapping v2 and v3"));
    },
    openCase(c, keepStep = false) {
      return recorded(`the case “${c.title}”`, true, () => {
        const outcome = arrived(apply(c.scene, "user", `the case “${c.title}”`));
        const step = keepStep ? settings.peek().step : null;
        if (outcome.ok) writeSettings({ ...settings.peek(), mode: c.mode, preset: c.name, step });
        return outcome;
      });
    },
    dealExercise(next) {
      return recorded("a new exercise scene", true, () => {
        const outcome = arrived(apply(next, "user", "a new exercise scene"));
        if (outcome.ok) writeSettings({ ...settings.peek(), mode: "ray", step: null, preset: null });
        return outcome;
      });
    },
    answerExercise(guess, estimate = null) {
      if (!GUESSES.includes(guess)) return refuse("That is not an answer to the question.", false);
      const answer = result.peek();
      if (!answer?.ok || !current.peek()) return refuse("Python has not answered this scene yet.", false);
      const before = exercise.peek();
      if (gradeOf(before, settings.peek()).done) return refuse("Every question of this set is answered.", false);
      const given = estimate !== null && Number.isFinite(estimate.u) && Number.isFinite(estimate.v) ? estimate : null;
      const expected = expectedGuess(answer.intersect);
      const right = guess === expected;
      exercise.value = {
        right: before.right + (right ? 1 : 0),
        asked: before.asked + 1,
        last: { question: before.asked + 1, scene: answer.scene, answer: guess, expected, right, estimate: given },
      };
      return { ok: true };
    },
    resumeExercise(saved) {
      const score = parseScore(saved);
      const questions = questionCount(settings.peek());
      if (!score || (questions !== null && score.asked > questions))
        return refuse("The kept score does not fit this exercise.", false);
      exercise.value = { ...score, last: null };
      return { ok: true };
    },
    applyLink(parsed) {
      recorded("the link", true, () => {
        notices.value = parsed.problems.slice(0, MAX_NOTICES);
        arrived(apply(parsed.scene, "link", "the link's scene"));
        // What the embedding page or the course chose at start (locks, the parent's origin, embed,
        // the exercise set and its pass mark) stays.
        const { lock, origin, embed, scorm, questions, pass, cases } = settings.peek();
        writeSettings(
          withStep({ ...parsed.settings, lock, origin, embed, scorm, questions, pass, cases }, parsed.settings.step),
        );
      });
    },
    undo: () => travel(undoStep, "Nothing to undo."),
    redo: () => travel(redoStep, "Nothing to redo."),
    resetScene() {
      const patch: Partial<Record<HandleName, Vec3>> = {};
      for (const name of HANDLE_NAMES) if (!isLocked(settings.peek(), name)) patch[name] = opened[name];
      if (Object.keys(patch).length === 0)
        return refuse("Every handle is fixed by this page: there is nothing to reset.");
      return recorded("resetting the scene", true, () => {
        const outcome = arrived(apply(patch, "user", "resetting the scene"));
        if (outcome.ok) writeSettings({ ...settings.peek(), preset: openedPreset });
        return outcome;
      });
    },
    setMode(mode) {
      if (settings.peek().mode !== mode) writeSettings({ ...settings.peek(), mode });
    },
    goToStep: (n) => writeSettings(withStep(settings.peek(), n)),
    closeWalkthrough: () => writeSettings(withStep(settings.peek(), null)),
    showEverything: (on) => writeSettings({ ...settings.peek(), everything: on === true }),
    setRays(n) {
      if (typeof n !== "number" || !Number.isInteger(n) || n < 1 || n > MAX_RAYS)
        return refuse(`Rays N must be a whole number from 1 to ${MAX_RAYS.toLocaleString("en-US")}.`);
      writeSettings({ ...settings.peek(), rays: n });
      return { ok: true };
    },
    setCone(degrees) {
      if (
        degrees !== null &&
        (typeof degrees !== "number" || !Number.isInteger(degrees) || degrees < 1 || degrees > MAX_CONE)
      )
        return refuse(`The cone's half-angle must be a whole number of degrees from 1 to ${MAX_CONE}.`);
      writeSettings({ ...settings.peek(), cone: degrees as number | null });
      return { ok: true };
    },
    togglePresent: () => writeSettings({ ...settings.peek(), present: !settings.peek().present }),
    setTheme: (theme) => writeSettings({ ...settings.peek(), theme }),
    startDrag(name) {
      if (isLocked(settings.peek(), name)) return refuse(`${name} is fixed by this page and cannot be moved.`);
      dragStart = scene.peek();
      dragging.value = name;
      return { ok: true };
    },
    endDrag() {
      const start = dragStart;
      const name = dragging.peek();
      dragStart = null;
      dragging.value = null;
      if (start && !sameScene(start, scene.peek()))
        history.value = record(history.peek(), { scene: start, what: `dragging ${name ?? "a handle"}` });
    },
    cancelDrag() {
      const name = dragging.peek();
      if (name && dragStart) apply({ [name]: dragStart[name] }, "user", `moving ${name}`);
      actions.endDrag();
    },
    notify(message) {
      const list = notices.peek();
      if (!list.includes(message)) notices.value = [...list, message].slice(-MAX_NOTICES);
    },
    dismissNotices: () => (notices.value = []),
    setEngine: (state) => (engine.value = state),
    receiveResult: (answer) => (result.value = answer),
    receiveFan: (answer) => (fan.value = answer),
    setMesh(mesh) {
      if (typeof mesh !== "string" || !(MESHES as readonly string[]).includes(mesh))
        return refuse(`The mesh must be one of ${MESHES.join(", ")}.`);
      writeSettings({ ...settings.peek(), mesh: mesh as MeshName });
      return { ok: true };
    },
    loadingMesh: (what) => patchSolid({ loading: what, error: null }),
    receiveMesh(mesh) {
      batch(() => {
        // A new mesh: the old crossings and voxels answer another solid.
        patchSolid({
          mesh,
          loading: null,
          error: null,
          crossings: null,
          closest: null,
          voxels: null,
          voxelizing: null,
          voxelSlice: null,
        });
        if (mesh.name === "file") writeSettings({ ...settings.peek(), mesh: "file" });
      });
    },
    meshFailed: (error) => patchSolid({ loading: null, error }),
    receiveCrossings: (answer) => patchSolid({ crossings: answer }),
    voxelizing: (n) => patchSolid({ voxelizing: n, voxelDone: 0, voxelCancelled: false }),
    receiveVoxels: (grid) => patchSolid({ voxels: grid, voxelizing: null, voxelSlice: null }),
    voxelProgress(done, total) {
      if (solid.peek().voxelizing === null || !(total > 0)) return;
      patchSolid({ voxelDone: Math.min(1, Math.max(0, done / total)) });
    },
    voxelsCancelled: () => patchSolid({ voxelizing: null, voxelCancelled: true }),
    setVoxelSlice(k) {
      const grid = solid.peek().voxels;
      if (!grid) return refuse("There is no voxel grid to slice yet: voxelize first.");
      const nz = grid.shape[2];
      if (k !== null && (typeof k !== "number" || !Number.isInteger(k) || k < 0 || k > nz))
        return refuse(`The slice must be a whole number from 0 to ${nz}.`);
      patchSolid({ voxelSlice: k === null || k === nz ? null : k });
      return { ok: true };
    },
    receiveClosest: (answer) => patchSolid({ closest: answer }),
    setNaive: (naive) => patchSolid({ naive }),
  };

  // "late" waits LATE_MS before it marks an answer that trails the scene: every drag has a frame
  // or two of that, and marking each would flicker and restyle the panels twice a frame.
  let timer: ReturnType<typeof setTimeout> | null = null;
  const stopLate = effect(() => {
    const behind = result.value !== null && !current.value;
    if (!behind) {
      if (timer !== null) clearTimeout(timer);
      timer = null;
      late.value = false;
    } else if (timer === null && !late.peek()) {
      timer = setTimeout(() => {
        timer = null;
        late.value = true;
      }, lateMs);
    }
  });

  const store: Store = {
    scene,
    settings,
    result,
    engine,
    current,
    late,
    notices,
    dragging,
    fan,
    fanCurrent,
    sceneArrivals,
    solid,
    exercise,
    history: historyView,
  };
  return {
    store,
    actions,
    dispose() {
      if (timer !== null) clearTimeout(timer);
      stopLate();
    },
  };
}
