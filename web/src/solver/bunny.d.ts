// The npm package bunny (CommonJS, no types): the Stanford bunny as plain arrays.
declare module "bunny" {
  export const positions: [number, number, number][];
  export const cells: [number, number, number][];
}
