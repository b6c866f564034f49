// Solid mode's panel: which mesh (a built-in or the user's STL, by picker or drop on the view),
// Python's crossings of the line P + αr in α order with the parity verdict, the shared-edge
// case with the naive count, and the voxel grid. Every number is raytri.mesh_web's.
import { effect } from "@preact/signals-core";
import { h, setText } from "../ui/dom";
import type { Actions } from "../state/actions";
import { formatNumber, formatVec } from "../state/format";
import type { Vec3 } from "../state/scene";
import { MESHES, type MeshName } from "../state/settings";
import { closestText, crossingCount, parityText, VOXEL_DEFAULT, VOXEL_MAX, VOXEL_MIN } from "../state/solid";
import type { Store } from "../state/store";
import type { SolidControls } from "../solver/solid";

const MESH_LABELS: Record<MeshName, string> = {
  cube: "Cube (split faces)",
  bunny: "Stanford bunny",
  torus: "Torus",
  lprism: "L-shaped prism",
  file: "Your own STL",
};

/** The shared-edge case: an axis ray of the split cube through a diagonal both faces share. */
export const EDGE_CASE = { P: [0.5, 0.5, 1] as Vec3, r: [0, 0, 1] as Vec3 };

export function mountSolidPanel(
  root: HTMLElement,
  store: Store,
  actions: Actions,
  controls: SolidControls,
  stage: HTMLElement,
): () => void {
  const select = h("select", { "data-testid": "solid-mesh", "aria-label": "Mesh" });
  for (const name of MESHES) select.append(h("option", { value: name }, MESH_LABELS[name]));
  select.addEventListener("change", () => actions.setMesh(select.value));
  const file = h("input", { type: "file", accept: ".stl,model/stl", "data-testid": "solid-file", class: "solid-file" });
  file.addEventListener("change", () => {
    const chosen = file.files?.[0];
    if (chosen) void controls.openFile(chosen);
    file.value = "";
  });
  const fileLabel = h("label", { class: "solid-open" }, "Open your own STL… ", file);
  const status = h("p", { "data-testid": "solid-status", class: "solid-status", role: "status" });
  const error = h("p", { "data-testid": "solid-error", class: "solid-error", role: "alert", hidden: true });
  const own = h("p", { "data-testid": "solid-own", class: "solid-note", hidden: true });
  const parity = h("p", { "data-testid": "solid-parity", class: "solid-parity" });
  const body = h("tbody");
  const table = h(
    "table",
    { "data-testid": "solid-crossings", class: "solid-table" },
    h(
      "thead",
      {},
      h("tr", {}, ...["#", "triangle", "α", "u", "v", "in / out"].map((t) => h("th", { scope: "col" }, t))),
    ),
    body,
  );
  const chosen = h("div", { "data-testid": "solid-triangle", class: "solid-chosen", hidden: true });
  const naive = h("input", { type: "checkbox", "data-testid": "solid-naive" });
  naive.addEventListener("change", () => actions.setNaive(naive.checked));
  const edgeCase = h("button", { type: "button", "data-testid": "solid-edge-case" }, "Ray through a shared edge");
  edgeCase.addEventListener("click", () => {
    actions.setMesh("cube");
    actions.setScene(EDGE_CASE);
  });
  const rule = h(
    "p",
    { class: "solid-note", "data-testid": "solid-rule" },
    "A ray through an edge two triangles share hits both (u or v is exactly 0 on the edge). " +
      "The naive inclusive test 0 ≤ u, 0 ≤ v, u + v ≤ 1 counts it twice and flips inside and outside; " +
      "the fix is a tie-break rule that gives each shared edge and vertex to exactly one of its triangles, so it counts once.",
  );
  const voxelN = h("input", {
    type: "number",
    min: String(VOXEL_MIN),
    max: String(VOXEL_MAX),
    step: "1",
    value: String(VOXEL_DEFAULT),
    "data-testid": "voxel-n",
    "aria-label": "Cells per axis",
  });
  const voxelize = h("button", { type: "button", "data-testid": "voxelize" }, "Voxelize");
  const voxelStatus = h("p", { "data-testid": "voxel-status", class: "solid-status", role: "status" });
  const voxelBar = h("progress", { "data-testid": "voxel-progress", max: "1", value: "0", hidden: true });
  const cancel = h("button", { type: "button", "data-testid": "voxel-cancel", hidden: true }, "Cancel");
  cancel.addEventListener("click", () => controls.cancelVoxelize());
  const slice = h("input", {
    type: "range",
    min: "0",
    step: "1",
    "data-testid": "voxel-slice",
    "aria-label": "Cut the grid at this z layer",
  });
  const sliceText = h("span", { class: "solid-slice-text" });
  const sliceRow = h("label", { class: "solid-row", hidden: true }, "slice ", slice, sliceText);
  slice.addEventListener("input", () => actions.setVoxelSlice(Number(slice.value)));
  const nearest = h("p", { "data-testid": "solid-closest", class: "solid-note" });
  voxelize.addEventListener("click", () => {
    const n = Number(voxelN.value);
    if (!Number.isInteger(n) || n < VOXEL_MIN || n > VOXEL_MAX)
      return actions.notify(`Cells per axis must be a whole number from ${VOXEL_MIN} to ${VOXEL_MAX}.`);
    controls.voxelize(n);
  });
  let selected: number | null = null;

  root.append(
    h("h2", {}, "Ray through a solid"),
    h("div", { class: "solid-row" }, select, fileLabel),
    h("p", { class: "solid-note" }, "…or drop an STL file (ASCII or binary) on the view."),
    status,
    error,
    own,
    parity,
    nearest,
    h("div", { class: "solid-scroll" }, table),
    chosen,
    h(
      "details",
      { class: "solid-details" },
      h("summary", {}, "A ray through a shared edge"),
      h("div", { class: "solid-row" }, edgeCase, h("label", {}, naive, " count like a naive inclusive test")),
      rule,
    ),
    h(
      "details",
      { class: "solid-details" },
      h("summary", {}, "Voxelize"),
      h("div", { class: "solid-row" }, h("label", {}, "cells per axis ", voxelN), voxelize, cancel),
      voxelBar,
      voxelStatus,
      sliceRow,
      h(
        "p",
        { class: "solid-note" },
        "Engineers turn a CAD model into such a grid of inside cells to get a simulation grid " +
          "(flow, heat, stress) from it: each cell is inside if a ray from its centre crosses the surface an odd number of times.",
      ),
    ),
  );

  // Drag-and-drop on the view: the file goes to Python as bytes.
  const onDragOver = (event: DragEvent) => {
    if (store.settings.peek().mode !== "solid") return;
    event.preventDefault();
    if (event.dataTransfer) event.dataTransfer.dropEffect = "copy";
  };
  const onDrop = (event: DragEvent) => {
    if (store.settings.peek().mode !== "solid") return;
    event.preventDefault();
    const dropped = event.dataTransfer?.files?.[0];
    if (dropped) void controls.openFile(dropped);
  };
  stage.addEventListener("dragover", onDragOver);
  stage.addEventListener("drop", onDrop);

  function showTriangle(i: number): void {
    const answer = store.solid.peek().crossings;
    const mesh = store.solid.peek().mesh;
    const c = answer?.crossings[i];
    if (!c || !mesh) return;
    const vertex = (k: number): Vec3 => {
      const at = mesh.indices[c.triangle * 3 + k]! * 3;
      return [mesh.positions[at]!, mesh.positions[at + 1]!, mesh.positions[at + 2]!];
    };
    const lines = [
      `Crossing ${i + 1}: triangle ${c.triangle}, its own system [−r e12 e13][α u v]ᵀ = P − v1`,
      `v1 = ${formatVec(vertex(0))}, v2 = ${formatVec(vertex(1))}, v3 = ${formatVec(vertex(2))}`,
      `α = ${formatNumber(c.alpha)}, u = ${formatNumber(c.u)}, v = ${formatNumber(c.v)}, p = ${formatVec(c.point)}`,
      c.boundary
        ? `On an edge or vertex of this triangle: ${c.counted ? "counted here" : "counted by its neighbour, not here"}.`
        : "Inside this triangle (0 < u, 0 < v, u + v < 1).",
    ];
    chosen.replaceChildren(...lines.map((line) => h("p", {}, line)));
    chosen.hidden = false;
  }

  const stop = effect(() => {
    const solidMode = store.settings.value.mode === "solid";
    root.hidden = !solidMode;
    const { mesh: meshName } = store.settings.value;
    if (select.value !== meshName) select.value = meshName;
    const {
      mesh,
      loading,
      error: why,
      crossings,
      voxels,
      voxelizing,
      voxelDone,
      voxelCancelled,
      voxelSlice,
      closest,
      naive: isNaive,
    } = store.solid.value;
    naive.checked = isNaive;
    select.querySelector<HTMLOptionElement>('option[value="file"]')!.disabled = mesh?.name !== "file";
    setText(
      status,
      loading
        ? `Loading ${loading}…`
        : mesh
          ? `${mesh.name === "file" ? mesh.file : MESH_LABELS[mesh.name as MeshName]}: ${mesh.indices.length / 3} triangles${mesh.closed ? ", closed" : ", not closed (the parity rule needs a closed surface)"}.`
          : "Waiting for Python…",
    );
    error.hidden = why === null;
    setText(error, why ?? "");
    own.hidden = mesh?.name !== "file";
    setText(
      own,
      mesh?.name === "file"
        ? `Your own mesh (${mesh.file}). The link says mesh=file: the file itself cannot be in a link.`
        : "",
    );
    if (!crossings) {
      setText(parity, mesh ? "Computing the crossings…" : "");
      body.replaceChildren();
      parity.dataset.count = "";
    } else {
      const { count, inside } = crossingCount(crossings, isNaive);
      setText(parity, parityText(crossings, isNaive) + (isNaive && count !== crossings.count ? " — wrong!" : ""));
      parity.dataset.count = String(count);
      parity.dataset.inside = String(inside);
      parity.dataset.python = String(crossings.inside);
      body.replaceChildren(
        ...crossings.crossings.map((c, i) => {
          const counted = c.counted || isNaive;
          const tr = h(
            "tr",
            {
              class: `${c.entering ? "solid-in" : "solid-out"}${c.ahead < 0 ? " solid-behind" : ""}`,
              "data-row": String(i + 1),
              tabindex: "0",
              "aria-selected": String(selected === i),
            },
            h("td", {}, String(i + 1)),
            h("td", {}, String(c.triangle)),
            h("td", {}, formatNumber(c.alpha)),
            h("td", {}, formatNumber(c.u)),
            h("td", {}, formatNumber(c.v)),
            h(
              "td",
              {},
              `${c.entering ? "in" : "out"}${c.ahead < 0 ? " (behind P)" : ""}${counted ? "" : " · shared, not counted"}`,
            ),
          );
          const choose = () => {
            selected = i;
            for (const row of body.children) row.setAttribute("aria-selected", String(row === tr));
            showTriangle(i);
          };
          tr.addEventListener("click", choose);
          tr.addEventListener("keydown", (e) => (e.key === "Enter" || e.key === " ") && (e.preventDefault(), choose()));
          return tr;
        }),
      );
      if (selected !== null && selected < crossings.crossings.length) showTriangle(selected);
      else chosen.hidden = true;
    }
    voxelize.disabled = !mesh;
    cancel.hidden = voxelBar.hidden = voxelizing === null;
    voxelBar.value = voxelDone;
    const made = voxels
      ? `${voxels.shape[0]}³ grid: ${voxels.filled.toLocaleString("en-US")} cells inside; Python took ${formatNumber(voxels.seconds * 1000, 3)} ms.`
      : "";
    setText(
      voxelStatus,
      voxelizing !== null
        ? `voxelizing… (${voxelizing}³ cells, ${Math.round(voxelDone * 100)} %)`
        : voxelCancelled
          ? `Cancelled.${made ? ` The grid before stays: ${made}` : ""}`
          : made,
    );
    sliceRow.hidden = !voxels;
    if (voxels) {
      const nz = voxels.shape[2];
      slice.max = String(nz);
      const k = voxelSlice ?? nz;
      if (Number(slice.value) !== k) slice.value = String(k);
      setText(sliceText, k === nz ? " all layers" : ` cut below z layer ${k} of ${nz}`);
    }
    nearest.hidden = !closest;
    setText(nearest, closest ? closestText(closest) : "");
    nearest.dataset.signed = closest ? String(closest.signed_distance) : "";
    voxelStatus.dataset.ms = voxels ? String(voxels.seconds * 1000) : "";
  });
  return () => {
    stop();
    stage.removeEventListener("dragover", onDragOver);
    stage.removeEventListener("drop", onDrop);
    root.replaceChildren();
  };
}
