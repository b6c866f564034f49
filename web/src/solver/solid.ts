// Solid mode's requests: three latest-wins channels over the solver's worker link. The mesh
// (a built-in, the bunny, or the user's STL as transferred bytes), the crossings of the ray
// P + αr (asked on every drag move, so a drag through the bunny builds no queue), and the
// voxel grid (a newer request replaces one that waits).
import { effect } from "@preact/signals-core";
import type { Actions } from "../state/actions";
import type { Vec3 } from "../state/scene";
import { sameVec3 } from "../state/scene";
import type { MeshName } from "../state/settings";
import {
  BUILTIN_PYTHON_NAMES,
  decodeFrame,
  decodeMesh,
  decodeVoxels,
  type CrossingsAnswer,
  type MeshClosestAnswer,
  type MeshData,
} from "../state/solid";
import type { Store } from "../state/store";
import type { SolverClient } from "./client";

/** A mesh to load: a built-in by its link name, or a file's bytes (kept to reload a new worker). */
type MeshJob =
  { name: Exclude<MeshName, "file">; key: number } | { name: "file"; file: string; bytes: ArrayBuffer; key: number };

interface CrossingsJob {
  P: Vec3;
  r: Vec3;
  mesh: MeshData;
}

interface ClosestJob {
  P: Vec3;
  mesh: MeshData;
}

interface VoxelJob {
  n: number;
  mesh: MeshData;
}

export interface SolidControls {
  /** Sends the user's STL to Python; a bad file leaves the mesh on screen and says why. */
  openFile(file: File): Promise<void>;
  voxelize(n: number): void;
  /** Stops the voxelization that runs; the grid before it stays. */
  cancelVoxelize(): void;
}

export function connectSolid(store: Store, actions: Actions, client: SolverClient): SolidControls {
  let nextKey = 1;
  const meshes = client.channel<MeshJob>({
    same: (a, b) => a.key === b.key,
    request: (job) =>
      job.name === "file"
        ? // A copy goes: the job keeps its bytes for a worker that restarts.
          (() => {
            const stl = job.bytes.slice(0);
            return { request: { type: "mesh-load", stl }, transfer: [stl] };
          })()
        : job.name === "bunny"
          ? { request: { type: "mesh-load", bunny: true } }
          : { request: { type: "mesh-load", builtin: BUILTIN_PYTHON_NAMES[job.name] } },
    onReply: (job, reply) => {
      if (reply.type !== "mesh-answer") return;
      const summary = JSON.parse(reply.json) as {
        ok: boolean;
        error?: string;
        closed?: boolean;
        bounds?: [Vec3, Vec3];
      };
      if (!summary.ok || !reply.buffer) {
        const what =
          job.name === "file" ? `“${job.file}” could not be read` : `The ${job.name} mesh could not be loaded`;
        actions.meshFailed(`${what}: ${summary.error ?? "no mesh came back"}. The mesh on screen stays.`);
        return;
      }
      try {
        const { positions, indices } = decodeMesh(reply.buffer);
        if (job.name === "file") lastFile = job;
        actions.receiveMesh({
          name: job.name,
          file: job.name === "file" ? job.file : null,
          positions,
          indices,
          closed: summary.closed === true,
          bounds: summary.bounds!,
        });
      } catch (err) {
        actions.meshFailed(`The mesh came back damaged (${String(err)}).`);
      }
    },
    timeoutMs: 60_000,
    timeoutWhy: "loading the mesh took longer than 60 s",
  });

  const crossings = client.channel<CrossingsJob>({
    same: (a, b) => a.mesh === b.mesh && sameVec3(a.P, b.P) && sameVec3(a.r, b.r),
    request: ({ P, r }) => ({ request: { type: "mesh-crossings", P, r } }),
    onReply: (job, reply) => {
      if (reply.type !== "mesh-crossings-answer" || store.solid.peek().mesh !== job.mesh) return;
      const answer = JSON.parse(reply.json) as { ok: boolean; error?: string } & CrossingsAnswer;
      if (!answer.ok) return actions.notify(`The crossings could not be computed: ${answer.error ?? "unknown error"}`);
      actions.receiveCrossings({ ...answer, P: job.P, r: job.r });
    },
    timeoutMs: 15_000,
    timeoutWhy: "the crossings took longer than 15 s",
  });

  const voxels = client.channel<VoxelJob>({
    same: (a, b) => a.n === b.n && a.mesh === b.mesh,
    request: ({ n }) => ({ request: { type: "mesh-voxelize", n } }),
    onProgress: (job, message) => {
      if (store.solid.peek().mesh === job.mesh) actions.voxelProgress(message.done, message.total);
    },
    onReply: (job, reply) => {
      if (reply.type !== "mesh-voxels" || store.solid.peek().mesh !== job.mesh) return;
      try {
        if (decodeFrame(reply.buffer).header.cancelled === true) return actions.voxelsCancelled();
        actions.receiveVoxels(decodeVoxels(reply.buffer));
      } catch (err) {
        actions.receiveVoxels(null);
        actions.notify(`Voxelizing failed: ${err instanceof Error ? err.message : String(err)}`);
      }
    },
    timeoutMs: 120_000,
    timeoutWhy: "voxelizing took longer than 120 s",
  });

  const closest = client.channel<ClosestJob>({
    same: (a, b) => a.mesh === b.mesh && sameVec3(a.P, b.P),
    request: ({ P }) => ({ request: { type: "mesh-closest", P } }),
    onReply: (job, reply) => {
      if (reply.type !== "mesh-closest-answer" || store.solid.peek().mesh !== job.mesh) return;
      const answer = JSON.parse(reply.json) as { ok: boolean; error?: string } & Omit<MeshClosestAnswer, "P">;
      actions.receiveClosest(answer.ok ? { ...answer, P: job.P } : null);
    },
    timeoutMs: 15_000,
    timeoutWhy: "the nearest point took longer than 15 s",
  });

  let lastFile: MeshJob | null = null;
  // The mesh follows mesh=… while in solid mode; mesh=file from a link has no file to show.
  effect(() => {
    const { mode, mesh } = store.settings.value;
    if (mode !== "solid") return;
    const held = store.solid.peek().mesh;
    if (mesh === "file") {
      if (lastFile) {
        if (held?.name !== "file") meshes.request(lastFile);
        return;
      }
      actions.notify("mesh=file: the link cannot carry the file itself. Open your STL again (the cube is shown).");
      actions.setMesh("cube");
      return;
    }
    if (held?.name === mesh && store.solid.peek().loading === null) return;
    actions.loadingMesh(mesh);
    meshes.request({ name: mesh, key: nextKey++ });
  });

  effect(() => {
    const mode = store.settings.value.mode;
    const { P, r } = store.scene.value;
    const mesh = store.solid.value.mesh;
    if (mode !== "solid" || !mesh) {
      crossings.cancel();
      closest.cancel();
      return;
    }
    crossings.request({ P, r, mesh });
    closest.request({ P, mesh });
  });

  return {
    async openFile(file) {
      actions.loadingMesh(file.name);
      const bytes = await file.arrayBuffer();
      meshes.request({ name: "file", file: file.name, bytes, key: nextKey++ });
    },
    voxelize(n) {
      const mesh = store.solid.peek().mesh;
      if (!mesh) return;
      if (store.solid.peek().voxelizing !== null) this.cancelVoxelize();
      actions.voxelizing(n);
      voxels.request({ n, mesh });
    },
    cancelVoxelize() {
      voxels.cancel();
      void client.call({ type: "mesh-cancel" }).catch(() => {});
    },
  };
}
