// Giving the main thread back between long pieces of start-up work, so that input and frames
// are served in between.

/** Resolves in a new task: pending input events and a due frame run first. */
export function yieldToInput(): Promise<void> {
  const scheduler = (globalThis as { scheduler?: { yield?: () => Promise<void> } }).scheduler;
  if (scheduler?.yield) return scheduler.yield();
  return new Promise((resolve) => setTimeout(resolve, 0));
}

/**
 * Resolves in a task after the next frame was drawn, or after `limitMs` where no frame comes
 * (a hidden tab, an iframe scrolled out of sight: browsers pause their frames).
 */
export function afterNextPaint(limitMs = 250): Promise<void> {
  return new Promise((resolve) => {
    requestAnimationFrame(() => setTimeout(resolve, 0));
    setTimeout(resolve, limitMs);
  });
}
