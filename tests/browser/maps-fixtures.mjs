// The maps the map tests open (tests/browser/maps*.test.mjs), made here, not copied from
// anywhere: a 60 × 40 ROS room (PGM + YAML) with a wall and a door, a Moving AI grid with a
// gap, and how the page sets the band as a user does.
import { settled } from './harness.mjs';

export const W = 60,
  H = 40,
  RES = 0.05,
  ORIGIN = [-1.5, -2.0];

/**
 * A binary P5 PGM: a 60 × 40 room, 2-px walls all round, and an inner wall at x 28–31 with
 * a door at y 30–35 (6 px), off the straight line between the default ends; free 254, occupied 0.
 */
export function roomPgm(door = true) {
  const px = new Uint8Array(W * H).fill(254);
  for (let y = 0; y < H; y++)
    for (let x = 0; x < W; x++) {
      const edge = x < 2 || y < 2 || x >= W - 2 || y >= H - 2;
      const wall = x >= 28 && x < 32 && !(door && y >= 30 && y < 36);
      if (edge || wall) px[y * W + x] = 0;
    }
  return Buffer.concat([Buffer.from(`P5\n${W} ${H}\n255\n`), Buffer.from(px)]);
}

export const YAML = `image: room.pgm\nresolution: ${RES}\norigin: [${ORIGIN[0]}, ${ORIGIN[1]}, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n`;

/** The ROS map_server convention, written out here: pixel-area (x, y down) → metres (y up). */
export const toMetres = (p) => [ORIGIN[0] + p[0] * RES, ORIGIN[1] + (H - p[1]) * RES];

export const pgmFile = (door = true) => ({
  name: 'room.pgm',
  mimeType: 'image/x-portable-graymap',
  buffer: roomPgm(door),
});
export const yamlFile = { name: 'room.yaml', mimeType: 'application/yaml', buffer: Buffer.from(YAML) };

/** A Moving AI grid, 20 × 12 cells: a wall at x = 10 from y = 4 down, a 4-cell gap above it. */
export function gapGrid() {
  const rows = [];
  for (let y = 0; y < 12; y++) {
    let r = '';
    for (let x = 0; x < 20; x++) r += x === 10 && y > 3 ? '@' : '.';
    rows.push(r);
  }
  return {
    name: 'gap.map',
    mimeType: 'text/plain',
    buffer: Buffer.from(`type octile\nheight 12\nwidth 20\nmap\n${rows.join('\n')}\n`),
  };
}

/** Set the band field as a user does: `shown` in the map's unit, `px` for the engine. */
export async function setBand(page, shown, px) {
  await page.locator('#vehicle-params').evaluate((d) => /** @type {HTMLDetailsElement} */ (d.open = true));
  await page.locator('#v-margin').fill(String(shown));
  await page.locator('#v-margin').dispatchEvent('change');
  await page.waitForFunction((m) => window.turnpath.editor.scene.margin === m, px);
  await settled(page);
}
