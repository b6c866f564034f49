import { describe, expect, it } from "vitest";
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
