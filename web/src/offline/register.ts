// Registers the service worker (vite-plugin-pwa / Workbox) and offers "Reload" when a new
// version is waiting. Where service workers or storage are refused (a sandboxed iframe, storage
// blocked), this does nothing and the page keeps working online. html[data-offline] is the
// test hook: "ready" once everything is cached for offline use.
//
// Only the tab whose Reload was clicked reloads. The others keep running the build they loaded
// (the service worker keeps that build's files while they are open, public/sw-keep.js) and say
// so; their own Reload later keeps the scene (the link), the Python edits and the score (storage).
import { registerSW } from "virtual:pwa-register";

export function registerOffline(bar: HTMLElement): void {
  let supported = false;
  try {
    supported = "serviceWorker" in navigator && Boolean(navigator.serviceWorker);
  } catch {
    supported = false; // an opaque origin may throw on the mere access
  }
  if (!supported) return;
  let chosen = false;
  let registration: ServiceWorkerRegistration | undefined;
  const reloadOnce = () => {
    if (document.documentElement.dataset.reloading === undefined) {
      document.documentElement.dataset.reloading = "";
      location.reload();
    }
  };
  const reload = () => {
    chosen = true;
    // Waiting: let it take over, then reload. A controlled tab hears controllerchange; a tab the
    // worker never controlled (the first visit) only sees the worker become active. Already
    // active (another tab chose first): nothing to wait for.
    const waiting = registration?.waiting;
    if (!waiting) return reloadOnce();
    waiting.addEventListener("statechange", () => waiting.state === "activated" && reloadOnce());
    setTimeout(reloadOnce, 10_000);
    void update(true);
  };
  let update: (reload?: boolean) => Promise<void> = async () => {};
  try {
    update = registerSW({
      onOfflineReady: () => (document.documentElement.dataset.offline = "ready"),
      onNeedRefresh: () => showUpdate(bar, "A new version of the lab is available.", reload),
      onNeedReload: () => {
        if (chosen) return reloadOnce();
        showUpdate(
          bar,
          "Another tab has the new version; this one keeps its own. Reload when you like: your scene, edits and score are kept.",
          reload,
        );
        bar.dataset.state = "elsewhere";
      },
      onRegisteredSW: (_url, r) => {
        registration = r;
        // Lets the service worker drop the files of builds no open tab runs any more.
        r?.active?.postMessage({ type: "raytri:prune" });
      },
      onRegisterError: () => (document.documentElement.dataset.offline = "unavailable"),
    });
    navigator.serviceWorker.addEventListener("controllerchange", () => {
      if (chosen) reloadOnce();
    });
  } catch {
    document.documentElement.dataset.offline = "unavailable";
  }
}

function showUpdate(bar: HTMLElement, message: string, reload: () => void): void {
  const text = document.createElement("span");
  text.textContent = message;
  const button = document.createElement("button");
  button.type = "button";
  button.textContent = "Reload";
  button.dataset.testid = "update-reload";
  button.addEventListener("click", reload);
  const later = document.createElement("button");
  later.type = "button";
  later.textContent = "Later";
  later.dataset.testid = "update-later";
  later.addEventListener("click", () => (bar.hidden = true));
  bar.replaceChildren(text, button, later);
  bar.dataset.state = "waiting";
  bar.hidden = false;
}
