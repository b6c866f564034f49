// A lazily loaded chunk can fail to arrive: a flaky network, or a tab opened before a new
// deployment asking for a file the host has since replaced. Try again a few times, waiting a
// little longer each time, before the caller offers a reload.

/** `load()`, tried `tries` times in all; the last error if every try fails. */
export async function importWithRetry<T>(load: () => Promise<T>, tries = 3, delayMs = 400): Promise<T> {
  let last: unknown;
  for (let attempt = 0; attempt < tries; attempt++) {
    try {
      return await load();
    } catch (err) {
      last = err;
      if (attempt < tries - 1) await new Promise((resolve) => setTimeout(resolve, delayMs * (attempt + 1)));
    }
  }
  throw last;
}
