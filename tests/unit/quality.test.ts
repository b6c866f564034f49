import { describe, expect, it } from "vitest";
import { chooseQuality, isSoftwareRenderer } from "../../web/src/view/quality";

describe("view quality", () => {
  it("recognises software rasterisers by name", () => {
    for (const name of [
      "ANGLE (Google, Vulkan 1.3.0 (SwiftShader Device (Subzero) (0x0000C0DE)), SwiftShader driver)",
      "llvmpipe (LLVM 15.0.6, 256 bits)",
      "ANGLE (Microsoft, Microsoft Basic Render Driver Direct3D11 vs_5_0 ps_5_0)",
    ])
      expect(isSoftwareRenderer(name)).toBe(true);
    for (const name of [
      "ANGLE (Intel, Mesa Intel(R) UHD Graphics 620 (KBL GT2), OpenGL 4.6)",
      "Apple M1",
      "Adreno (TM) 640",
      "",
    ])
      expect(isSoftwareRenderer(name)).toBe(false);
  });

  it("keeps a GPU's antialiasing and the screen's pixel ratio, moving or not", () => {
    expect(chooseQuality("Apple M1", 2)).toMatchObject({
      software: false,
      antialias: true,
      restRatio: 2,
      movingRatio: 2,
    });
    expect(chooseQuality("Adreno (TM) 640", 3)).toMatchObject({ restRatio: 2, movingRatio: 2 });
    expect(chooseQuality("Intel", 0)).toMatchObject({ restRatio: 1, movingRatio: 1 });
  });

  it("on a software rasteriser: no MSAA, coarse while moving, the screen's ratio at rest", () => {
    const q = chooseQuality("SwiftShader", 1);
    expect(q).toMatchObject({ software: true, antialias: false, restRatio: 1 });
    expect(q.movingRatio).toBeLessThan(1);
    expect(chooseQuality("llvmpipe", 2).restRatio).toBe(2);
  });
});
