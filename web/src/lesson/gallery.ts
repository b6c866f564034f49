// The cases gallery: one link per named scene (a permalink with the scene and preset=name).
// A click sets the scene and the mode at once; the caption of the open case says what to notice.
import { effect } from "@preact/signals-core";
import { CASES, caseHash, findCase } from "../cases/cases";
import type { Actions } from "../state/actions";
import { h, mathText, setText } from "../ui/dom";
import { sameScene } from "../state/scene";
import type { Store } from "../state/store";

export function mountGallery(root: HTMLElement, store: Store, actions: Actions): () => void {
  const caption = h("p", { class: "gallery-caption", "data-testid": "case-caption" });
  const list = h("ul", { class: "gallery-list" });
  const links = CASES.map((c) => {
    const a = h("a", { href: caseHash(c), "data-testid": `case-${c.name}`, "data-case": c.name }, c.title);
    a.addEventListener("click", (event) => {
      event.preventDefault();
      actions.openCase(c);
    });
    list.append(h("li", {}, a));
    return a;
  });
  root.replaceChildren(caption, list);
  root.dataset.testid = "gallery";

  const stop = effect(() => {
    const preset = store.settings.value.preset;
    const c = findCase(preset);
    // A preset whose scene was since moved is no longer that case.
    const open = c && sameScene(c.scene, store.scene.value) ? c : undefined;
    for (const a of links) a.setAttribute("aria-current", String(a.dataset.case === open?.name));
    if (open) caption.replaceChildren(h("strong", {}, `${open.title}: `), ...mathText(open.caption));
    else setText(caption, "Pick a case; each one shows a situation a student must meet.");
    caption.dataset.case = open?.name ?? "";
  });
  return () => {
    stop();
    root.replaceChildren();
  };
}
