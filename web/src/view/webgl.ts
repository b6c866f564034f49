// Whether this browser can draw with WebGL at all, asked before three.js is even downloaded:
// WebGL may be turned off (a flag, a policy), the GPU blocklisted, or the session remote. No
// three.js here, so the page knows which view to load without loading the 3D one.

/** True when a WebGL2 or WebGL context can be made (the probe's context is released at once). */
export function webglAvailable(): boolean {
  try {
    const canvas = document.createElement("canvas");
    const gl = canvas.getContext("webgl2") ?? canvas.getContext("webgl");
    gl?.getExtension("WEBGL_lose_context")?.loseContext();
    return gl !== null;
  } catch {
    return false;
  }
}
