// How finely to draw for this machine. With a GPU: antialiased, at the screen's pixel ratio,
// always. With a software rasteriser (SwiftShader, llvmpipe: no GPU, as in VMs, CI and some
// school PCs) every pixel is drawn by the CPU and each frame is copied back for compositing, so
// the view skips multisampling, draws at half resolution while something moves (dragging,
// orbiting) and at the screen's resolution once it rests. Supersampling at rest (2×) smoothed
// the edges but made every frame at rest — an answer, a typed number, a progress note — cost
// four times as much: 0.4 s of main thread per frame on a slow 2-core machine.

const SOFTWARE = /SwiftShader|llvmpipe|softpipe|software|Basic Render Driver/i;

export interface Quality {
  /** The renderer's name as WebGL reports it (unmasked where the browser allows). */
  renderer: string;
  software: boolean;
  antialias: boolean;
  /** Drawing-buffer pixels per CSS pixel at rest and while something moves. */
  restRatio: number;
  movingRatio: number;
}

export const isSoftwareRenderer = (name: string): boolean => SOFTWARE.test(name);

/** The quality for a renderer name and the screen's devicePixelRatio. */
export function chooseQuality(renderer: string, devicePixelRatio: number): Quality {
  const screen = Math.min(Math.max(devicePixelRatio || 1, 1), 2);
  const software = isSoftwareRenderer(renderer);
  return software
    ? { renderer, software, antialias: false, restRatio: screen, movingRatio: 0.5 }
    : { renderer, software, antialias: true, restRatio: screen, movingRatio: screen };
}

/** WebGL's renderer name: RENDERER, or the unmasked name where RENDERER is generic. */
export function rendererName(gl: WebGLRenderingContext | WebGL2RenderingContext): string {
  const name = String(gl.getParameter(gl.RENDERER));
  if (!/^WebKit WebGL$/i.test(name)) return name;
  const info = gl.getExtension("WEBGL_debug_renderer_info");
  return info ? String(gl.getParameter(info.UNMASKED_RENDERER_WEBGL)) : name;
}

/** Asks a throwaway context which renderer this browser uses (antialias is fixed at creation). */
export function probeQuality(): Quality {
  const canvas = document.createElement("canvas");
  const gl = canvas.getContext("webgl2") ?? canvas.getContext("webgl");
  const name = gl ? rendererName(gl) : "";
  gl?.getExtension("WEBGL_lose_context")?.loseContext();
  return chooseQuality(name, window.devicePixelRatio);
}
