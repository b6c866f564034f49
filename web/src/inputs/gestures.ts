// What the pointer does in the 3D view and the (u, v) plane: one table for the "?" help (the
// keys held during a drag are the shortcut registry's, listed there from it).

export const GESTURES: readonly { gesture: string; does: string }[] = [
  { gesture: "Drag a sphere", does: "moves it in the plane facing you" },
  { gesture: "Shift+drag (or Alt+drag)", does: "moves it in depth, towards or away from you" },
  { gesture: "Drag the background", does: "orbits the view" },
  { gesture: "Wheel or pinch", does: "zooms" },
  { gesture: "Drag the dot in the (u, v) plane", does: "moves P parallel to the triangle, r kept" },
  { gesture: "One finger (phone)", does: "drags a sphere or orbits; two fingers zoom" },
];
