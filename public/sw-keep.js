// Imported by the service worker Workbox generates (vite.config.ts, workbox.importScripts).
// When a new build installs, Workbox's activation drops the previous build's files from its
// precache; tabs still running that build would then ask the host for chunks it no longer has
// (the Python tab's editor, the solver's worker after a restart). So: at install, copy the
// previous build's hashed files (assets/, immutable) aside, together with the ids of the tabs
// open at that moment; serve assets/ from any cache that holds them; drop a copy once none of
// those tabs is left (a reloaded tab gets a new id).
const scope = self.registration.scope;
const KEEP = `raytri-previous-${scope}`;
const TABS = `${scope}__raytri_tabs__`;
const hashed = (url) => url.startsWith(scope) && /^assets\/[^/]+$/.test(url.slice(scope.length).split("?")[0]);

async function keepPrevious() {
  const precache = (await caches.keys()).find((name) => name.startsWith("workbox-precache-") && name.endsWith(scope));
  if (!precache) return; // a first install: there is no previous build
  const tabs = await self.clients.matchAll({ type: "window", includeUncontrolled: true });
  if (tabs.length === 0) return;
  const from = await caches.open(precache);
  const to = await caches.open(`${KEEP}${Date.now()}`);
  for (const request of await from.keys()) {
    if (!hashed(request.url)) continue;
    const response = await from.match(request);
    if (response) await to.put(request, response);
  }
  await to.put(TABS, new Response(JSON.stringify(tabs.map((tab) => tab.id))));
}

async function prune() {
  const open = new Set((await self.clients.matchAll({ type: "window", includeUncontrolled: true })).map((t) => t.id));
  for (const name of await caches.keys()) {
    if (!name.startsWith(KEEP)) continue;
    const cache = await caches.open(name);
    const ids = await (await cache.match(TABS))?.json().catch(() => []);
    if (!Array.isArray(ids) || !ids.some((id) => open.has(id))) await caches.delete(name);
  }
}

self.addEventListener("install", (event) => event.waitUntil(keepPrevious().catch(() => {})));
self.addEventListener("activate", (event) => event.waitUntil(prune().catch(() => {})));
self.addEventListener("message", (event) => {
  if (event.data?.type === "raytri:prune") event.waitUntil(prune().catch(() => {}));
});
// Registered before Workbox's own route: hashed names never change content, so any copy will do.
self.addEventListener("fetch", (event) => {
  const { request } = event;
  if (request.method !== "GET" || !hashed(request.url)) return;
  event.respondWith(caches.match(request, { ignoreVary: true }).then((cached) => cached ?? fetch(request)));
});
