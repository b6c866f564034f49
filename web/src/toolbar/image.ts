// "Save image": a PNG of the 3D view (WebGL canvas + its HTML labels) with the numbers below it,
// drawn on a 2D canvas, so a student's screenshot carries the verdict and α, u, v.
import { formatNumber, formatVec } from "../state/format";
import type { Store } from "../state/store";
import { describeVerdict } from "../panels/describe";
import { THEMES } from "../state/palette";
import type { ViewHandle } from "../view";

/** The lines of text under the picture: the verdict and Python's numbers for this scene. */
export function imageCaption(store: Store): string[] {
  const result = store.result.peek();
  const scene = store.scene.peek();
  const lines = [describeVerdict(result, store.engine.peek()).headline];
  if (result?.ok) {
    const x = result.intersect;
    lines.push(`α = ${formatNumber(x.alpha)}   u = ${formatNumber(x.u)}   v = ${formatNumber(x.v)}`);
    if (x.point) lines.push(`p = P + αr = ${formatVec(x.point)}`);
  }
  lines.push(
    `v1 = ${formatVec(scene.v1)}  v2 = ${formatVec(scene.v2)}  v3 = ${formatVec(scene.v3)}  P = ${formatVec(scene.P)}  r = ${formatVec(scene.r)}`,
  );
  return lines;
}

/**
 * `text` broken into lines no wider than `maxWidth`: first at its double spaces (between the
 * caption's quantities), then at single spaces; a piece wider than the line stands alone.
 */
export function wrapText(text: string, maxWidth: number, measure: (s: string) => number): string[] {
  const lines: string[] = [];
  let line = "";
  for (const group of text.split("  ")) {
    for (const piece of measure(group) <= maxWidth ? [group] : group.split(" ")) {
      const sep = line === "" ? "" : piece === group ? "  " : " ";
      if (line !== "" && measure(line + sep + piece) > maxWidth) {
        lines.push(line);
        line = piece;
      } else line += sep + piece;
    }
  }
  if (line !== "") lines.push(line);
  return lines;
}

const captionFont = (first: boolean, scale: number) =>
  `${first ? 700 : 500} ${(first ? 18 : 15) * scale}px system-ui, sans-serif`;

export function composeImage(view: ViewHandle, store: Store): HTMLCanvasElement {
  const captured = view.capture();
  if (!captured) throw new Error("there is no 3D view to save (WebGL is off)");
  const { canvas: gl, root } = captured;
  const box = root.getBoundingClientRect();
  const scale = gl.width / Math.max(1, box.width);
  const lineHeight = 22 * scale;
  const out = document.createElement("canvas");
  out.width = gl.width;
  let ctx = out.getContext("2d")!;
  // Wrapped to the picture's width: in a narrow iframe the coordinates take several lines.
  const caption = imageCaption(store).flatMap((text, i) => {
    ctx.font = captionFont(i === 0, scale);
    return wrapText(text, out.width - 24 * scale, (s) => ctx.measureText(s).width).map((line) => ({
      line,
      first: i === 0,
    }));
  });
  out.height = gl.height + Math.ceil(lineHeight * (caption.length + 0.8));
  ctx = out.getContext("2d")!;
  const css = getComputedStyle(document.documentElement);
  ctx.fillStyle = css.getPropertyValue("--panel").trim() || THEMES.light.page.panel;
  ctx.fillRect(0, 0, out.width, out.height);
  ctx.drawImage(gl, 0, 0);

  // The labels are HTML over the canvas: draw each visible one where it is on screen.
  ctx.textBaseline = "middle";
  ctx.textAlign = "center";
  for (const label of root.querySelectorAll<HTMLElement>(".rt-label")) {
    const r = label.getBoundingClientRect();
    if (r.width === 0 || label.style.display === "none") continue;
    const style = getComputedStyle(label);
    ctx.font = `${style.fontStyle} ${style.fontWeight} ${parseFloat(style.fontSize) * scale}px ${style.fontFamily}`;
    ctx.fillStyle = style.color;
    const x = (r.left + r.width / 2 - box.left) * scale;
    const y = (r.top + r.height / 2 - box.top) * scale;
    ctx.fillText(label.textContent ?? "", x, y);
  }

  ctx.textAlign = "left";
  ctx.fillStyle = css.getPropertyValue("--ink").trim() || THEMES.light.page.ink;
  caption.forEach(({ line, first }, i) => {
    ctx.font = captionFont(first, scale);
    ctx.fillText(line, 12 * scale, gl.height + lineHeight * (i + 0.9));
  });
  return out;
}

/** Downloads the composed image as raytri-lab.png. */
export async function saveImage(view: ViewHandle, store: Store): Promise<void> {
  const canvas = composeImage(view, store);
  const blob = await new Promise<Blob | null>((resolve) => canvas.toBlob(resolve, "image/png"));
  if (!blob) throw new Error("the browser could not encode the image");
  const url = URL.createObjectURL(blob);
  const a = document.createElement("a");
  a.href = url;
  a.download = "raytri-lab.png";
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}
