import { describe, expect, it } from "vitest";
import { wrapText } from "../../web/src/share/image";
import { pythonSnippet } from "../../web/src/share/python";
import { DEFAULT_SCENE } from "../../web/src/state/scene";
import { nextThemeChoice, resolveTheme } from "../../web/src/theme/resolve";

describe("Copy as Python", () => {
  it("writes every handle as exact float literals and uses numpy only", () => {
    const code = pythonSnippet({ ...DEFAULT_SCENE, P: [0.1, -2, 1e-7], r: [1e21, 0, -1] });
    expect(code).toContain("P = np.array([0.1, -2.0, 1e-7])");
    expect(code).toContain("r = np.array([1e+21, 0.0, -1.0])");
    expect(code).toContain("v1 = np.array([0.0, 0.0, 0.0])");
    expect(code).toContain("np.linalg.inv(A)");
    expect(code).toContain("A = np.column_stack((-r, e12, e13))");
    expect(code).toContain("0 <= u <= 1 and 0 <= v <= 1 and u + v <= 1");
    const imports = code.split("\n").filter((line) => /^\s*(import|from)\s/.test(line));
    expect(imports).toEqual(["import numpy as np"]);
  });

  it("writes -0 as 0.0", () => {
    expect(pythonSnippet({ ...DEFAULT_SCENE, P: [-0, 0, 1] })).toContain("P = np.array([0.0, 0.0, 1.0])");
  });
});

describe("themes", () => {
  it("presenter mode is high contrast; else the choice; else the system", () => {
    expect(resolveTheme({ present: true, theme: "dark" }, true)).toBe("contrast");
    expect(resolveTheme({ present: false, theme: "light" }, true)).toBe("light");
    expect(resolveTheme({ present: false, theme: null }, true)).toBe("dark");
    expect(resolveTheme({ present: false, theme: null }, false)).toBe("light");
  });

  it("the theme button cycles auto → light → dark → auto", () => {
    expect(nextThemeChoice(null)).toBe("light");
    expect(nextThemeChoice("light")).toBe("dark");
    expect(nextThemeChoice("dark")).toBeNull();
  });
});

describe("the saved image's caption", () => {
  const measure = (s: string) => s.length * 7; // a monospace stand-in: 7 px a character
  const coordinates = "v1 = (0, 0, 0)  v2 = (2, 0, 0)  v3 = (0, 2, 0)  P = (0.5, 0.5, 1.5)  r = (0.1, 0.1, −1)";

  it("wraps the coordinates line at an iframe's width, between quantities, losing nothing", () => {
    const lines = wrapText(coordinates, 300, measure);
    expect(lines.length).toBeGreaterThan(1);
    for (const line of lines) expect(measure(line)).toBeLessThanOrEqual(300);
    expect(lines.join("  ")).toBe(coordinates);
    expect(lines[0]).toBe("v1 = (0, 0, 0)  v2 = (2, 0, 0)");
  });

  it("keeps a line that fits as it is, and breaks a long quantity at spaces", () => {
    expect(wrapText(coordinates, 10_000, measure)).toEqual([coordinates]);
    const lines = wrapText("P = (0.123456, 0.654321, 1.5)", 100, measure);
    expect(lines.join(" ")).toBe("P = (0.123456, 0.654321, 1.5)");
    expect(lines.length).toBeGreaterThan(1);
  });
});
