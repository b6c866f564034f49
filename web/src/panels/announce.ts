// A polite live region that speaks at most once per interval (the last sentence wins),
// so a drag that flips the verdict 60 times a second does not flood a screen reader.

export interface Announcer {
  say(text: string): void;
  dispose(): void;
}

export function createAnnouncer(el: HTMLElement, intervalMs = 1000): Announcer {
  el.setAttribute("aria-live", "polite");
  el.setAttribute("aria-atomic", "true");
  let pending: string | null = null;
  let spoken = "";
  let timer: ReturnType<typeof setTimeout> | null = null;
  let lastAt = -Infinity;

  const flush = () => {
    timer = null;
    if (pending === null) return;
    if (pending !== spoken) el.textContent = spoken = pending;
    pending = null;
    lastAt = performance.now();
  };
  return {
    say(text) {
      pending = text;
      if (timer !== null) return;
      const wait = Math.max(0, lastAt + intervalMs - performance.now());
      timer = setTimeout(flush, wait);
    },
    dispose() {
      if (timer !== null) clearTimeout(timer);
      timer = null;
    },
  };
}
