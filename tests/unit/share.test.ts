import { execFileSync } from "node:child_process";
import { existsSync } from "node:fs";
import { beforeAll, describe, expect, it } from "vitest";
import { wrapText } from "../../web/src/toolbar/image";
import { pythonSnippet } from "../../web/src/toolbar/python";
import { DEFAULT_SCENE, type Scene } from "../../web/src/state/scene";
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

  // Run under CPython with numpy: the snippet's first word is raytri's exact status, for the far
  // scenes where a rounding tolerance used to misjudge, and it explains (not raises) when A is
  // singular.
  const PYTHON = existsSync(".venv/bin/python") ? ".venv/bin/python" : "python3";
  const unit = { v1: [0, 0, 0], v2: [1, 0, 0], v3: [0, 1, 0] } as const;
  const far = { v1: [1e15, 1e15, 0], v2: [1e15 + 1, 1e15, 0], v3: [1e15, 1e15 + 1, 0] } as const;
  const gallery = { v1: [0, 0, 0], v2: [2, 0, 0], v3: [0, 2, 0] } as const;
  const down = [0, 0, -1] as const;
  const scenes: Record<string, Scene> = {
    "a clear miss from 1e17 away": { ...unit, P: [-3, -3, 1e17], r: down },
    "u = 1000 from 1e20 away": { ...unit, P: [1000, 0.25, 1e20], r: down },
    "u = 1.01 from 1e14 away": { ...unit, P: [1.01, 0, 1e14], r: down },
    "mixed scales": { v1: [0, 0, 0], v2: [1e20, 0, 0], v3: [0, 1e-20, 0], P: [1e19, -1e-21, 1], r: down },
    "far from the origin, a hit": { ...far, P: [1e15 + 0.25, 1e15 + 0.25, 1], r: down },
    "far from the origin, a miss": { ...far, P: [1e15 - 2, 1e15 + 0.5, 10], r: down },
    degenerate: { v1: [0, 0, 0], v2: [2, 0, 0], v3: [4, 0, 0], P: [0.5, 0.5, 1], r: down },
    parallel: { ...gallery, P: [0.5, 0.5, 1], r: [1, 0, 0] },
    "in the plane": { ...gallery, P: [-1, 0.5, 0], r: [1, 0, 0] },
  };
  let statuses: Record<string, string> = {};
  beforeAll(() => {
    const script =
      "import json, sys\nsys.path.insert(0, 'py')\nfrom raytri import intersect\n" +
      "scenes = json.loads(sys.argv[1])\nprint(json.dumps({k: intersect(s['P'], s['r'], s['v1'], " +
      "s['v2'], s['v3']).status for k, s in scenes.items()}))";
    const out = execFileSync(PYTHON, ["-c", script, JSON.stringify(scenes)], { encoding: "utf8" });
    statuses = JSON.parse(out) as Record<string, string>;
  }, 60_000);

  it.each(Object.keys(scenes))(
    "prints raytri's verdict: %s",
    (name) => {
      const out = execFileSync(PYTHON, ["-c", pythonSnippet(scenes[name]!)], { encoding: "utf8" });
      const last = out.trim().split("\n").at(-1)!;
      expect(last.split(/[ :]/)[0]).toBe(statuses[name]);
    },
    60_000,
  );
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
