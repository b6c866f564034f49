// Registers the service worker (vite-plugin-pwa / Workbox) and offers "Reload" when a new
// version is waiting. Where service workers or storage are refused (a sandboxed iframe, storage
// blocked), this does nothing and the page keeps working online. html[data-offline] is the
// test hook: "ready" once everything is cached for offline use.
import { registerSW } from "virtual:pwa-register";

export function registerOffline(bar: HTMLElement): void {
  let supported = false;
  try {
    supported = "serviceWorker" in navigator && Boolean(navigator.serviceWorker);
  } catch {
    supported = false; // an opaque origin may throw on the mere access
  }
  if (!supported) return;
  try {
    const update = registerSW({
      onOfflineReady: () => (document.documentElement.dataset.offline = "ready"),
      onNeedRefresh: () => showUpdate(bar, () => void update(true)),
      onRegisterError: () => (document.documentElement.dataset.offline = "unavailable"),
    });
  } catch {
    document.documentElement.dataset.offline = "unavailable";
  }
}

function showUpdate(bar: HTMLElement, reload: () => void): void {
  const text = document.createElement("span");
  text.textContent = "A new version of the lab is available.";
  const button = document.createElement("button");
  button.type = "button";
  button.textContent = "Reload";
  button.dataset.testid = "update-reload";
  button.addEventListener("click", reload);
  const later = document.createElement("button");
  later.type = "button";
  later.textContent = "Later";
  later.addEventListener("click", () => (bar.hidden = true));
  bar.replaceChildren(text, button, later);
  bar.hidden = false;
}
