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

/**
 * A field of n regular hexagons (radius 20) in rows of `cols`, 105 apart, from (60, 60): a
 * dense map of 6n corners, in a box of the given size with the ends in its corners.
 * @param {number} n @param {number} cols @param {number} width @param {number} height
 */
export function hexagonField(n, cols, width, height) {
  const obstacles = [];
  for (let i = 0; i < n; i++) {
    const cx = 60 + (i % cols) * 105,
      cy = 60 + Math.floor(i / cols) * 105;
    obstacles.push(
      [0, 1, 2, 3, 4, 5].map((k) => [
        Math.round(cx + 20 * Math.cos((k * Math.PI) / 3)),
        Math.round(cy + 20 * Math.sin((k * Math.PI) / 3)),
      ]),
    );
  }
  return { version: 1, width, height, start: [2, 2], goal: [width - 2, height - 2], margin: 1, obstacles };
}
