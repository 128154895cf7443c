// A small GIF89a encoder for the browser tests: one frame, a global colour table and
// variable-width LZW with clear codes (the dictionary is reset when it fills), so a test
// can upload a GIF it made itself instead of a committed binary.

/**
 * Encode palette indices as a GIF89a file.
 * @param {number} width
 * @param {number} height
 * @param {Uint8Array} indices one palette index per pixel, rows top to bottom
 * @param {number[][]} palette [r, g, b] colours, at most 256
 * @returns {Buffer}
 */
export function encodeGif(width, height, indices, palette) {
  if (indices.length !== width * height) throw new Error('one index per pixel');
  if (palette.length < 1 || palette.length > 256) throw new Error('1 to 256 colours');
  let bits = 1;
  while (1 << bits < palette.length) bits++;
  const table = [];
  for (let i = 0; i < 1 << bits; i++) table.push(...(palette[i] ?? [0, 0, 0]));
  for (const v of indices) if (v >= palette.length) throw new Error(`index ${v} is not in the palette`);
  const minCodeSize = Math.max(2, bits);
  const data = lzw(minCodeSize, indices);
  const blocks = [];
  for (let i = 0; i < data.length; i += 255) {
    const part = data.subarray(i, i + 255);
    blocks.push(part.length, ...part);
  }
  const u16 = (/** @type {number} */ v) => [v & 255, v >> 8];
  return Buffer.from([
    ...Buffer.from('GIF89a', 'ascii'),
    // Logical screen: size, a global table of 2^bits colours, background 0, square pixels.
    ...u16(width),
    ...u16(height),
    0x80 | ((bits - 1) << 4) | (bits - 1),
    0,
    0,
    ...table,
    // One image covering the screen, not interlaced, no local table.
    0x2c,
    ...u16(0),
    ...u16(0),
    ...u16(width),
    ...u16(height),
    0,
    minCodeSize,
    ...blocks,
    0,
    0x3b,
  ]);
}

/**
 * GIF's LZW: codes from minCodeSize + 1 up to 12 bits, packed least significant bit first.
 * @param {number} minCodeSize @param {Uint8Array} indices @returns {Uint8Array}
 */
export function lzw(minCodeSize, indices) {
  const clear = 1 << minCodeSize;
  const end = clear + 1;
  /** @type {number[]} */ const out = [];
  let acc = 0,
    nbits = 0;
  let size = minCodeSize + 1;
  let next = end + 1;
  /** (prefix code, next index) → code @type {Map<number, number>} */
  let dict = new Map();
  const emit = (/** @type {number} */ code) => {
    acc |= code << nbits;
    nbits += size;
    while (nbits >= 8) {
      out.push(acc & 255);
      acc >>>= 8;
      nbits -= 8;
    }
  };
  emit(clear);
  if (indices.length === 0) {
    emit(end);
    if (nbits > 0) out.push(acc & 255);
    return Uint8Array.from(out);
  }
  let prefix = indices[0];
  for (let i = 1; i < indices.length; i++) {
    const k = indices[i];
    const key = prefix * 256 + k;
    const code = dict.get(key);
    if (code !== undefined) {
      prefix = code;
      continue;
    }
    emit(prefix);
    if (next < 4096) {
      dict.set(key, next++);
      // The decoder adds its entry one code later, so it widens when it has seen
      // next - 1 entries: the code after this one is read with the wider size.
      if (next > 1 << size && size < 12) size++;
    } else {
      emit(clear);
      dict = new Map();
      size = minCodeSize + 1;
      next = end + 1;
    }
    prefix = k;
  }
  emit(prefix);
  emit(end);
  if (nbits > 0) out.push(acc & 255);
  return Uint8Array.from(out);
}

/**
 * Rasterise polygons (no antialiasing: a pixel is inside when its centre is) into palette
 * indices: 0 outside, polygon i gets colour 1 + (i mod (colours - 1)).
 * @param {number} width @param {number} height @param {number[][][]} polygons @param {number} colours
 */
export function rasterize(width, height, polygons, colours) {
  const px = new Uint8Array(width * height);
  polygons.forEach((poly, i) => {
    const c = 1 + (i % (colours - 1));
    for (let y = 0; y < height; y++) {
      for (let x = 0; x < width; x++) {
        if (inside(poly, x + 0.5, y + 0.5)) px[y * width + x] = c;
      }
    }
  });
  return px;
}

/** Even-odd point in polygon. @param {number[][]} poly @param {number} x @param {number} y */
function inside(poly, x, y) {
  let r = false;
  for (let i = 0, j = poly.length - 1; i < poly.length; j = i++) {
    const [xi, yi] = poly[i],
      [xj, yj] = poly[j];
    if (yi > y !== yj > y && x < ((xj - xi) * (y - yi)) / (yj - yi) + xi) r = !r;
  }
  return r;
}
