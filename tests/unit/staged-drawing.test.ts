// The staged first frame (view/staged-drawing.ts): what is held back from the camera, the order
// the groups come in, what is compiled before it is shown, and finish() for a capture.
import { describe, expect, it } from "vitest";
import {
  BufferGeometry,
  Group,
  Line,
  type Material,
  LineBasicMaterial,
  Mesh,
  MeshBasicMaterial,
  Object3D,
  PerspectiveCamera,
  Scene,
} from "three";
import { stageDrawing, WAITING_LAYER } from "../../web/src/view/staged-drawing";

function world() {
  const scene = new Scene();
  const camera = new PerspectiveCamera();
  const mesh = (name: string) => Object.assign(new Mesh(new BufferGeometry(), new MeshBasicMaterial()), { name });
  const handles = new Group().add(mesh("v1"));
  const triangle = new Group().add(mesh("face"), new Line(new BufferGeometry(), new LineBasicMaterial()));
  const label = Object.assign(new Object3D(), { name: "label" }); // as a CSS2DObject: nothing to draw
  triangle.add(label);
  const plane = new Group().add(mesh("patch"));
  scene.add(handles, triangle, plane);
  const compiled: Object3D[] = [];
  let renders = 0;
  const target = {
    renderer: { compile: (object: Object3D) => (compiled.push(object), new Set<Material>()) },
    scene,
    camera,
    requestRender: () => renders++,
  };
  // A wait the test releases by hand, one step at a time.
  const pending: (() => void)[] = [];
  const wait = () => new Promise<void>((resolve) => pending.push(resolve));
  const step = async () => {
    pending.shift()!();
    await new Promise((r) => setTimeout(r, 0));
  };
  const seen = (o: Object3D) => o.layers.test(camera.layers);
  return {
    scene,
    camera,
    handles,
    triangle,
    label,
    plane,
    target,
    wait,
    step,
    seen,
    compiled,
    renders: () => renders,
  };
}

describe("stageDrawing", () => {
  it("draws only what is not held at first, then one step per idle moment, each compiled first", async () => {
    const w = world();
    const staged = stageDrawing(w.target, [[w.triangle], [w.plane]], w.wait);
    const [face, edge] = w.triangle.children;
    expect(w.seen(w.handles.children[0]!)).toBe(true);
    expect([face, edge, w.plane.children[0]].map((o) => w.seen(o!))).toEqual([false, false, false]);
    expect(face!.layers.isEnabled(WAITING_LAYER)).toBe(true);
    expect(w.seen(w.label)).toBe(true); // labels are HTML: nothing to compile
    expect(staged.waiting).toBe(2);

    await w.step();
    expect(w.compiled).toEqual([w.triangle]);
    expect([face, edge].map((o) => w.seen(o!))).toEqual([true, true]);
    expect(w.seen(w.plane.children[0]!)).toBe(false);
    expect(w.renders()).toBe(1);

    await w.step();
    expect(w.seen(w.plane.children[0]!)).toBe(true);
    expect(w.compiled).toEqual([w.triangle, w.plane]);
    expect(staged.waiting).toBe(0);
    expect(w.renders()).toBe(2);
  });

  it("finish() shows everything at once and the schedule stops", async () => {
    const w = world();
    const staged = stageDrawing(w.target, [[w.triangle], [w.plane]], w.wait);
    staged.finish();
    expect([...w.triangle.children, ...w.plane.children].filter((o) => o !== w.label).every(w.seen)).toBe(true);
    expect(staged.waiting).toBe(0);
    await w.step();
    expect(w.compiled).toEqual([]);
    expect(w.renders()).toBe(0);
  });

  it("gives back the layers an object had, and leaves objects added later alone", async () => {
    const w = world();
    const patch = w.plane.children[0]!;
    patch.layers.enable(2);
    const staged = stageDrawing(w.target, [[w.plane]], w.wait);
    const late = new Mesh(new BufferGeometry(), new MeshBasicMaterial());
    w.plane.add(late);
    expect(w.seen(late)).toBe(true);
    await w.step();
    expect(patch.layers.isEnabled(0) && patch.layers.isEnabled(2)).toBe(true);
    expect(patch.layers.isEnabled(WAITING_LAYER)).toBe(false);
    staged.dispose();
  });

  it("dispose() stops it where it is", async () => {
    const w = world();
    const staged = stageDrawing(w.target, [[w.triangle], [w.plane]], w.wait);
    staged.dispose();
    await w.step();
    expect(w.compiled).toEqual([]);
    expect(w.seen(w.plane.children[0]!)).toBe(false);
  });
});
