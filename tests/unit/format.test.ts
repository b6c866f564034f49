import { describe, expect, it } from "vitest";
import { exactNumber, formatNumber, formatVec, texNumber } from "../../web/src/state/format";

describe("formatNumber", () => {
  it.each([
    [0, "0"],
    [-0, "0"],
    [1, "1"],
    [0.5, "0.5"],
    [1 / 3, "0.3333"],
    [-2.25, "-2.25"],
    [12345.678, "12350"],
    [123456, "1.235e5"],
    [0.000123, "1.23e-4"],
    [1e-300, "1e-300"],
    [null, "—"],
  ])("%s → %s", (x, expected) => {
    expect(formatNumber(x)).toBe(expected);
  });

  it("formats vectors and TeX", () => {
    expect(formatVec([1, 0.25, -3])).toBe("(1, 0.25, -3)");
    expect(texNumber(2.5e-7)).toBe("\\text{2.5×10⁻⁷}"); // one run too: no new markup
    expect(texNumber(-1.25e12)).toBe("\\text{−1.25×10¹²}");
    expect(texNumber(null)).toBe("\\text{—}");
    expect(texNumber(-0.325)).toBe("\\text{−0.325}"); // one run whatever the sign (patched in place)
    expect(texNumber(12)).toBe("\\text{12}");
  });

  it("gives exact strings that read back", () => {
    for (const x of [0.1 + 0.2, -1 / 3, 5e-324, 1e21, -0]) expect(Number(exactNumber(x))).toBe(x === 0 ? 0 : x);
    expect(exactNumber(-0)).toBe("0");
  });
});
