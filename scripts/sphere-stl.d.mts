export function sphereStl(rings: number, segments: number): Buffer;
