// Scenes the teaching tests use that the app's examples (www/examples.js) do not hold; read
// by the fixture host in the browser and by teach.test.mjs in Node (plain data, no imports).
// Pixel-area frame, y down.

/** A vertical segment from start to goal through a square: the paper's sampling cannot see it. */
export const VERTICAL = Object.freeze({
  version: 1,
  width: 200,
  height: 200,
  start: [100, 10],
  goal: [100, 190],
  obstacles: [
    [
      [80, 80],
      [120, 80],
      [120, 120],
      [80, 120],
    ],
  ],
  margin: 0,
  convexify: true,
  visibility: 'exact',
  search: 'dijkstra',
});
