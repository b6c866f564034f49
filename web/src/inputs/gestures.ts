// What the pointer does in the 3D view and the (u, v) plane: one table for the keyboard-and-
// gestures help (the view's corner hint says the same in one line).

export const GESTURES: readonly { gesture: string; does: string }[] = [
  { gesture: "Drag a sphere", does: "moves it in the plane facing you" },
  { gesture: "Shift+drag (or Alt+drag)", does: "moves it in depth, towards or away from you" },
  { gesture: "X / Y / Z while dragging", does: "moves it along that axis only (press again: free)" },
  { gesture: "Esc while dragging", does: "puts it back where the drag began" },
  { gesture: "Drag the background", does: "orbits the view" },
  { gesture: "Wheel or pinch", does: "zooms" },
  { gesture: "Drag the dot in the (u, v) plane", does: "moves P parallel to the triangle, r kept" },
  { gesture: "One finger (phone)", does: "drags a sphere or orbits; two fingers zoom" },
];
