// If the app's module never runs (e.g. an iframe sandbox without allow-same-origin refuses
// module scripts), say so instead of a blank page. main.ts marks <html data-app-started>
// first thing. A file, not an inline script, so a strict CSP (no 'unsafe-inline') allows it.
setTimeout(function () {
  if (document.documentElement.hasAttribute("data-app-started")) return;
  var p = document.createElement("p");
  p.className = "startup-failed";
  p.setAttribute("role", "alert");
  p.setAttribute("data-testid", "startup-failed");
  p.textContent =
    "The lab could not start here: this frame does not allow its scripts to load. " +
    'Open it in its own tab, or embed it with sandbox="allow-scripts allow-same-origin".';
  document.body.prepend(p);
}, 8000);
