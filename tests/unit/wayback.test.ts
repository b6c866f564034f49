// The way back and the way in, in pure parts: Ctrl/⌘ shortcuts in the registry and how keys read
// in the "?" help, when the first visit's prompt shows, and the embed's line on what may move.
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { DEFAULT_SETTINGS, type Settings } from "../../web/src/state/settings";
import { wantsWelcome } from "../../web/src/lesson/welcome";
import { lockHintText } from "../../web/src/view/hint";

const settings = (patch: Partial<Settings>): Settings => ({ ...DEFAULT_SETTINGS, ...patch });

describe("the shortcut registry's Ctrl/⌘ keys", () => {
  const saved = { window: globalThis.window, Element: globalThis.Element };
  beforeAll(() => {
    Object.assign(globalThis, { window: new EventTarget(), Element: class {} });
  });
  afterAll(() => Object.assign(globalThis, saved));

  const press = (key: string, mods: Partial<Record<"ctrlKey" | "metaKey" | "shiftKey" | "altKey", boolean>> = {}) => {
    const event = Object.assign(new Event("keydown", { cancelable: true }), {
      key,
      ctrlKey: false,
      metaKey: false,
      shiftKey: false,
      altKey: false,
      repeat: false,
      ...mods,
    });
    window.dispatchEvent(event);
    return event.defaultPrevented;
  };

  it("Ctrl+Z, ⌘Z and Ctrl+Shift+Z each reach their own shortcut; a plain Z or Ctrl+Alt+Z neither", async () => {
    const { addShortcut } = await import("../../web/src/inputs/shortcuts");
    const ran: string[] = [];
    const removers = [
      addShortcut({ keys: ["z"], modifiers: "mod", description: "undo", run: () => ran.push("undo") }),
      addShortcut({ keys: ["z"], modifiers: "mod+shift", description: "redo", run: () => ran.push("redo") }),
    ];
    expect(press("z", { ctrlKey: true })).toBe(true);
    press("z", { metaKey: true });
    press("Z", { ctrlKey: true, shiftKey: true });
    expect(press("z")).toBe(false);
    press("z", { ctrlKey: true, altKey: true });
    expect(ran).toEqual(["undo", "undo", "redo"]);
    removers.forEach((remove) => remove());
  });

  it("a plain key shortcut does not fire with Ctrl held (Ctrl+P is the browser's print)", async () => {
    const { addShortcut } = await import("../../web/src/inputs/shortcuts");
    const ran: string[] = [];
    const remove = addShortcut({ keys: ["p"], description: "present", run: () => ran.push("p") });
    press("p", { ctrlKey: true });
    press("P", { shiftKey: true });
    expect(ran).toEqual(["p"]);
    remove();
  });

  it("keys read as the help lists them", async () => {
    const { keyLabel } = await import("../../web/src/inputs/shortcuts");
    expect(keyLabel({ keys: ["z"], modifiers: "mod" })).toBe("Ctrl+Z");
    expect(keyLabel({ keys: ["z"], modifiers: "mod+shift" })).toBe("Ctrl+Shift+Z");
    expect(keyLabel({ keys: ["z"], modifiers: "mod" }, true)).toBe("⌘Z");
    expect(keyLabel({ keys: ["ArrowRight", "PageDown"] })).toBe("→ / Page Down");
    expect(keyLabel({ keys: ["x", "y", "z"], modifiers: "any" })).toBe("X / Y / Z");
    expect(keyLabel({ keys: ["Escape"] })).toBe("Esc");
  });
});

describe("the first visit's prompt", () => {
  it("shows on a plain first visit only", () => {
    expect(wantsWelcome(DEFAULT_SETTINGS, null)).toBe(true);
    expect(wantsWelcome(DEFAULT_SETTINGS, "1")).toBe(false); // dismissed before
    expect(wantsWelcome(settings({ embed: true }), null)).toBe(false);
    expect(wantsWelcome(settings({ present: true }), null)).toBe(false);
    expect(wantsWelcome(settings({ step: 2 }), null)).toBe(false);
    expect(wantsWelcome(settings({ preset: "edge-hit" }), null)).toBe(false);
    expect(wantsWelcome(settings({ mode: "fan" }), null)).toBe(false);
  });
});

describe("the line on what may be moved", () => {
  it("names the free and the fixed handles, as the mode shows them", () => {
    expect(lockHintText(settings({}))).toBeNull();
    expect(lockHintText(settings({ lock: ["v1", "v2", "v3"] }))).toEqual({
      long: "You can move P and r · v1, v2 and v3 are fixed by this page",
      short: "You can move P and r",
    });
    expect(lockHintText(settings({ lock: ["v1"] }))?.long).toBe(
      "You can move v2, v3, P and r · v1 is fixed by this page",
    );
    expect(lockHintText(settings({ lock: ["v1", "v2", "v3", "P"], mode: "distance" }))).toEqual({
      long: "Nothing can be moved here: v1, v2, v3 and P are fixed by this page",
      short: "Nothing can be moved here",
    });
    expect(lockHintText(settings({ lock: ["v1", "v2", "v3"], mode: "solid" }))).toBeNull();
  });
});
