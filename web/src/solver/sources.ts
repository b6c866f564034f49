// The solver's own files, emitted by Vite as plain assets next to the app (never inlined,
// never copied into a JS string): the worker fetches and imports exactly these.
import type { SolverSource } from "./protocol";

const urls = import.meta.glob("../../../py/raytri/*.py", { query: "?url", import: "default", eager: true });

export const SOLVER_SOURCES: SolverSource[] = Object.entries(urls).map(([path, url]) => ({
  name: path.slice(path.lastIndexOf("/") + 1),
  url: new URL(url as string, import.meta.url).href,
}));
