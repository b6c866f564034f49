// "Copy as Python": a short numpy-only script that rebuilds the lecture's system for the current
// scene and prints α, u, v and the inside test, so a student gets the same numbers in a notebook.
// Pure (a string from a Scene), so it is unit-tested, and run under CPython there and in the
// page test. A degenerate triangle (n = 0) or a parallel ray (r · n = 0) is said, not inverted.
import { exactNumber } from "../state/format";
import { HANDLE_NAMES, type Scene } from "../state/scene";

/** A JavaScript number as a Python float literal that reads back as the same double. */
const pyNumber = (x: number): string => {
  const text = exactNumber(x);
  return /[.eE]/.test(text) ? text : `${text}.0`;
};

export function pythonSnippet(scene: Scene): string {
  const vectors = HANDLE_NAMES.map((name) => `${name} = np.array([${scene[name].map(pyNumber).join(", ")}])`);
  return [
    "# Ray–Triangle Lab: where does the ray P + αr cross the triangle v1 v2 v3?",
    "import numpy as np",
    "",
    ...vectors,
    "",
    "e12 = v2 - v1",
    "e13 = v3 - v1",
    "n = np.cross(e12, e13)  # the triangle's normal",
    "",
    "# [−r e12 e13] [α u v]ᵀ = P − v1",
    "A = np.column_stack((-r, e12, e13))",
    "b = P - v1",
    "if not n.any():",
    '    print("degenerate: n = e12 × e13 = 0, the vertices are on one line: no plane, no (u, v).")',
    "elif r @ n == 0:",
    '    print("parallel: r · n = 0, so det A = 0: A has no inverse, no single crossing.")',
    "else:",
    "    alpha, u, v = np.linalg.inv(A) @ b",
    "    inside = 0 <= u <= 1 and 0 <= v <= 1 and u + v <= 1",
    '    print(f"alpha = {float(alpha)!r}")',
    '    print(f"u = {float(u)!r}")',
    '    print(f"v = {float(v)!r}")',
    '    print("p = P + alpha r =", P + alpha * r)',
    '    print("inside" if inside else "outside", "(behind P: alpha < 0)" if alpha < 0 else "")',
    "",
  ].join("\n");
}
