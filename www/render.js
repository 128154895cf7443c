// @ts-check
// Draws every layer of the map on the canvas. Geometry is drawn in world coordinates
// (one transform), text and markers in screen coordinates so they stay legible at any zoom.
import { outerRing, ringsOf } from './engine.js';

/**
 * @typedef {import('./view.js').View} View
 * @typedef {import('./types.js').PlanView} PlanView
 * @typedef {import('./types.js').Scene} Scene
 * @typedef {{width:number, height:number, image:ImageBitmap|null, binary:Uint8Array, edges:Uint8Array,
 *   boundaryPoints:Uint32Array, boundaryOffsets:Uint32Array, turningPoints:Float64Array, turningOffsets:Uint32Array,
 *   threshold:number, timings:number[], binaryCanvas?:OffscreenCanvas, edgesCanvas?:OffscreenCanvas,
 *   source?:number, optionsKey?:string}} DetectionView
 *   (source: which image the pixels came from; optionsKey: the detection settings used, as JSON)
 * @typedef {{color: string, text: string, dash?: boolean}} LegendEntry
 * @typedef {((ctx: CanvasRenderingContext2D, view: View) => void) & {hidesPath?: () => boolean,
 *   legend?: () => LegendEntry[], keepClear?: (labels: import('./labels.js').Labels, view: View) => void}} Overlay
 *   (hidesPath: the overlay asks for the path layer to wait, e.g. until a step-through reaches the goal;
 *   legend: what its lines mean, with the numbers, for a slide's legend; keepClear: the lines it
 *   draws that the node labels, placed before it draws, must not sit under)
 * @typedef {{scene:Scene, plan:PlanView|null, detection:DetectionView|null, layers:Record<string, boolean>,
 *   selected:number, hover:{kind:string, index:number, vertex?:number}|null, draft:number[][]|null, draftCursor:number[]|null,
 *   overlays:Overlay[], exporting?:boolean, labelBounds?:number[], sceneVersion?:number}} RenderState
 *   (exporting: a picture for slides: white around the map, no grid, shadow or editing handles;
 *   labelBounds: the screen box [x0, y0, x1, y1] labels stay inside, the whole view by default;
 *   sceneVersion: the editor's count of changes other than the ends (`Editor.shapes`), which
 *   keys the static layer's cache: without it nothing is cached)
 */

import { startFrame } from './labels.js';
import { capNearest, capNote, drawCapNotes } from './dense.js';
import { keptLayer } from './layercache.js';

/** Layer ids (the share link's layer keys), their labels (exactly as the issue names them) and colours. */
export const LAYERS = [
  { id: 'image', label: 'Image', color: '#94a3b8', image: true },
  { id: 'binary', label: 'Binary', color: '#1e3a8a', image: true },
  { id: 'edges', label: 'Edges', color: '#0891b2', image: true },
  { id: 'boundaries', label: 'Boundaries', color: '#16a34a', image: true },
  { id: 'turningPoints', label: 'Turning points', color: '#db2777', image: true },
  { id: 'obstacles', label: 'Obstacles', color: '#334155' },
  { id: 'margin', label: 'Safety margin', color: '#d97706' },
  { id: 'visibility', label: 'Visibility graph', color: '#0ea5e9' },
  { id: 'forbidden', label: 'Forbidden paths', color: '#ef4444' },
  { id: 'path', label: 'Path', color: '#7c3aed' },
  { id: 'labels', label: 'Node labels D1…Dk', color: '#0f172a' },
];

// Which layers a new map shows is the engine's (`Layers::default`, engine.js startingLayers).

const C = {
  // Around the workspace: the page's --stage colour (light or dark), read by setStageColour.
  outside: '#e8edf3',
  map: '#ffffff',
  grid: 'rgba(15, 23, 42, 0.05)',
  obstacleFill: 'rgba(51, 65, 85, 0.72)',
  obstacleOverImage: 'rgba(51, 65, 85, 0.22)',
  obstacleLine: '#1e293b',
  marginFill: 'rgba(251, 191, 36, 0.22)',
  marginLine: 'rgba(217, 119, 6, 0.9)',
  visible: 'rgba(14, 165, 233, 0.5)',
  forbidden: 'rgba(239, 68, 68, 0.75)',
  path: '#7c3aed',
  halo: 'rgba(255, 255, 255, 0.92)',
  boundary: '#16a34a',
  turning: '#db2777',
  start: '#16a34a',
  goal: '#dc2626',
  select: '#7c3aed',
  handle: '#ffffff',
};

/** The colour around the workspace follows the page's theme. @param {string} colour */
export function setStageColour(colour) {
  if (colour) C.outside = colour;
}

/** Make a tinted overlay image of a 0/1 mask. @param {Uint8Array} mask @param {number} w @param {number} h @param {number[]} rgba */
function maskCanvas(mask, w, h, rgba) {
  const c = new OffscreenCanvas(w, h);
  const g = /** @type {OffscreenCanvasRenderingContext2D} */ (c.getContext('2d'));
  const img = g.createImageData(w, h);
  const d = img.data;
  const n = Math.min(mask.length, w * h);
  for (let i = 0; i < n; i++) {
    if (mask[i]) {
      d[4 * i] = rgba[0];
      d[4 * i + 1] = rgba[1];
      d[4 * i + 2] = rgba[2];
      d[4 * i + 3] = rgba[3];
    }
  }
  g.putImageData(img, 0, 0);
  return c;
}

/**
 * Paint each polygon `i` of flat `xy`/`offsets` (those with `keep[i]`, or all) as its own
 * path: one path of thousands of rings fills and strokes several times slower in Chromium
 * than ring by ring (5,000 vertices: 5.4 ms against 1.6). Overlapping polygons are not
 * drawn this way where the fill is translucent (see `fillRings`).
 * @param {CanvasRenderingContext2D} ctx @param {Float64Array} xy @param {Uint32Array} offsets
 * @param {() => void} paint @param {Uint8Array} [keep]
 */
function eachPoly(ctx, xy, offsets, paint, keep) {
  for (let i = 0; i + 1 < offsets.length; i++) {
    const a = offsets[i],
      b = offsets[i + 1];
    if (b - a < 2 || (keep && !keep[i])) continue;
    ctx.beginPath();
    ctx.moveTo(xy[2 * a], xy[2 * a + 1]);
    for (let j = a + 1; j < b; j++) ctx.lineTo(xy[2 * j], xy[2 * j + 1]);
    ctx.closePath();
    paint();
  }
}

/**
 * Paint each band as its own path (as `eachPoly`): its exterior ring and the rings of its
 * rooms, each closed on itself. The engine lists every exterior first (ring i is band i),
 * then every room; `holeOf[j]` is the band of room ring `exteriors + j`.
 * @param {CanvasRenderingContext2D} ctx @param {import('./types.js').Polys} bands @param {() => void} paint
 */
function eachBand(ctx, bands, paint) {
  const { xy, offsets } = bands;
  const holeOf = bands.holeOf ?? new Uint32Array(0);
  if (holeOf.length === 0) return eachPoly(ctx, xy, offsets, paint);
  const exteriors = offsets.length - 1 - holeOf.length;
  /** @type {number[][]} */
  const rooms = Array.from({ length: exteriors }, () => []);
  holeOf.forEach((band, j) => rooms[band]?.push(exteriors + j));
  const ring = (/** @type {number} */ i) => {
    const a = offsets[i],
      b = offsets[i + 1];
    if (b - a < 2) return;
    ctx.moveTo(xy[2 * a], xy[2 * a + 1]);
    for (let k = a + 1; k < b; k++) ctx.lineTo(xy[2 * k], xy[2 * k + 1]);
    ctx.closePath();
  };
  for (let i = 0; i < exteriors; i++) {
    ctx.beginPath();
    ring(i);
    for (const h of rooms[i]) ring(h);
    paint();
  }
}

/** Outlines of more vertices than this are drawn one screen pixel wide. */
const DENSE_OUTLINE_VERTICES = 2000;

/**
 * Whether a map's outlines are drawn 1 px wide: Chromium strokes a line of one device
 * pixel about five times faster than a wider one (5,000 vertices: 1.1 ms against 5.6),
 * and on so many corners the thinner line reads as well.
 * @param {PlanView|null} plan
 */
function denseOutlines(plan) {
  return !!plan && plan.inflated.xy.length / 2 > DENSE_OUTLINE_VERTICES;
}

/** Maps of more rings than this fill ring by ring (see `fillRings`). */
const RING_BY_RING = 200;

/**
 * Fill the scene's plain rings in one translucent colour. A few hundred rings are one
 * nonzero path (overlaps no darker); more are filled ring by ring, several times faster
 * in Chromium (5,000 vertices: 1.6 ms against 5.4), where an overlap shows darker (an
 * offscreen layer drawn at the colour's alpha would hide that but costs 3 ms a frame).
 * @param {CanvasRenderingContext2D} ctx @param {ReadonlyArray<unknown>} polys scene obstacles
 * @param {string} fill
 */
function fillRings(ctx, polys, fill) {
  ctx.fillStyle = fill;
  if (polys.length <= RING_BY_RING) {
    scenePolysPath(ctx, /** @type {number[][][]} */ (polys));
    ctx.fill();
    return;
  }
  for (const p of polys) {
    if (!Array.isArray(p) || p.length < 2) continue; // holed entries: fillHoled
    ctx.beginPath();
    addRing(ctx, p);
    ctx.fill();
  }
}

/**
 * Fill scene-v2 obstacles with holes (`{outer, holes}` entries) with their rooms cut out:
 * every ring one sub-path, filled even-odd, so either ring orientation works.
 * @param {CanvasRenderingContext2D} ctx
 * @param {ReadonlyArray<unknown>} obstacles scene entries: rings, or (version 2) `{outer, holes}`
 * @param {string} fill
 */
export function fillHoled(ctx, obstacles, fill) {
  ctx.fillStyle = fill;
  for (const entry of obstacles) {
    if (Array.isArray(entry)) continue; // a simple polygon has no holes to cut out
    const rings = ringsOf(entry);
    if (!rings.length) continue;
    // One entry a path (its rings even-odd): entries do not overlap (see `eachPoly`).
    ctx.beginPath();
    for (const ring of rings) {
      if (ring.length < 2) continue;
      addRing(ctx, ring);
    }
    ctx.fill('evenodd');
  }
}

/** Append one closed ring of `[x, y]` points to the current path. @param {CanvasRenderingContext2D} ctx @param {number[][]} ring */
function addRing(ctx, ring) {
  ctx.moveTo(ring[0][0], ring[0][1]);
  for (let j = 1; j < ring.length; j++) ctx.lineTo(ring[j][0], ring[j][1]);
  ctx.closePath();
}

/** @param {CanvasRenderingContext2D} ctx @param {number[][][]} polys */
function scenePolysPath(ctx, polys) {
  ctx.beginPath();
  for (const p of polys) {
    if (!Array.isArray(p) || p.length < 2) continue; // holed entries: fillHoled
    addRing(ctx, p);
  }
}

/** @param {CanvasRenderingContext2D} ctx @param {Float64Array} nodes @param {Uint32Array} pairs */
function pairsPath(ctx, nodes, pairs) {
  ctx.beginPath();
  for (let i = 0; i + 1 < pairs.length; i += 2) {
    const a = pairs[i],
      b = pairs[i + 1];
    ctx.moveTo(nodes[2 * a], nodes[2 * a + 1]);
    ctx.lineTo(nodes[2 * b], nodes[2 * b + 1]);
  }
}

/**
 * The one key of the static layer (`drawStatic`, kept by layercache.js): what its pixels
 * depend on, compared item by item (===). The canvas and the view (pan, zoom, resize, dpr); the stage colour (the theme); the map
 * (the editor's count of changes other than the ends, the scene and detection objects); the
 * layers it draws; the plan's arrays it draws (a plan of the ends alone keeps the last
 * plan's obstacles and bands, planner.js `whole`; the graph's arrays are new with every
 * plan, and hold the ends' own edges, so with a graph layer on the layer is kept only while
 * the plan stays). Null: not cached (an export, or a caller that gives no `sceneVersion`).
 * @param {CanvasRenderingContext2D} ctx @param {View} view @param {RenderState} s
 * @returns {unknown[]|null}
 */
function staticKey(ctx, view, s) {
  if (s.exporting || s.sceneVersion === undefined) return null;
  const { plan: p, layers: L } = s;
  return [
    ...[ctx, ctx.canvas.width, ctx.canvas.height, view.width, view.height, view.dpr],
    ...[view.scale, view.tx, view.ty, view.yUp, C.outside],
    ...[s.sceneVersion, s.scene, s.detection],
    ...[L.image, L.binary, L.edges, L.boundaries, L.margin, L.obstacles, L.visibility, L.forbidden],
    ...[p?.margin, p?.inflated, p?.obstacles, p?.reshaped],
    ...(p && (L.visibility || L.forbidden) ? [p.nodes, p.visible, p.forbidden] : []),
  ];
}

/**
 * Everything draw() paints before the path, none of which moves with the ends: the stage,
 * the workspace, the picture's layers, the bands, the obstacles and the graph layers. Leaves
 * the world transform set; returns the notes of the dense layers drawn as a capped sample
 * (dense.js: one rule).
 * @param {CanvasRenderingContext2D} ctx @param {View} view @param {RenderState} s @param {number} px
 */
function drawStatic(ctx, view, s, px) {
  const { scene, plan, detection: det, layers: L } = s;
  const k = view.dpr;
  ctx.fillStyle = s.exporting ? C.map : C.outside;
  if (s.exporting) {
    ctx.setTransform(k, 0, 0, k, 0, 0);
    ctx.fillRect(0, 0, view.width, view.height); // the picture's box (an SVG records it as one rect)
  } else {
    // Every device pixel (the view's CSS size times the dpr may fall short of the canvas's
    // rounded size): the layer never shows what was drawn before it, cached or not.
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.fillRect(0, 0, ctx.canvas.width, ctx.canvas.height);
  }
  ctx.setTransform(...view.matrix(k));
  ctx.lineJoin = 'round';
  ctx.lineCap = 'round';

  drawWorkspace(ctx, view, scene, s.exporting, px);
  if (det) drawImageStages(ctx, view, det, L, px);
  if (plan && L.margin && plan.margin > 0) {
    // Bands that touch are one polygon, so they never overlap: one path each, its rooms'
    // rings in it (no ring is bridged to another; even-odd keeps a room clear).
    ctx.fillStyle = C.marginFill;
    ctx.strokeStyle = C.marginLine;
    ctx.lineWidth = (denseOutlines(plan) ? 1 : 1.2) * px;
    ctx.setLineDash([5 * px, 4 * px]);
    eachBand(ctx, plan.inflated, () => {
      ctx.fill('evenodd');
      ctx.stroke();
    });
    ctx.setLineDash([]);
  }
  if (L.obstacles) drawObstacles(ctx, scene, plan, det && (L.image || L.binary || L.edges), px);
  /** @type {string[]} */
  const notes = [];
  if (plan) drawGraph(ctx, view, plan, L, px, notes);
  return notes;
}

/**
 * Draw the whole view: the static layer (`drawStatic`: blitted from its cache while its key
 * stays), then what moves with the ends, the hover and the overlays.
 * @param {CanvasRenderingContext2D} ctx @param {View} view @param {RenderState} s
 */
export function draw(ctx, view, s) {
  // Every frame from the same state: nothing one frame (or an overlay) leaves set shows in the next.
  ctx.save();
  try {
    drawFrame(ctx, view, s);
  } finally {
    ctx.restore();
  }
}

/** @param {CanvasRenderingContext2D} ctx @param {View} view @param {RenderState} s */
function drawFrame(ctx, view, s) {
  const { scene, plan, detection: det, layers: L } = s;
  const k = view.dpr;
  const px = 1 / view.scale; // one CSS pixel in world units
  const notes = keptLayer(ctx, staticKey(ctx, view, s), () => drawStatic(ctx, view, s, px));
  ctx.setTransform(...view.matrix(k));
  // A teaching overlay may hold the path back (the step-through has not reached the goal).
  const showPath = L.path && !s.overlays.some((o) => o.hidesPath?.());
  if (plan && showPath && plan.reachable && plan.path.length >= 4) drawPath(ctx, plan, px);

  // Screen-space marks.
  ctx.setTransform(k, 0, 0, k, 0, 0);
  if (det && L.turningPoints) drawTurningPoints(ctx, view, det.turningPoints, asDetected(scene, det.turningPoints));
  drawCapNotes(ctx, view, notes);

  if (!s.exporting) drawHandles(ctx, view, s);

  if (plan && showPath && plan.reachable) {
    ctx.fillStyle = C.path;
    for (let i = 2; i + 3 < plan.path.length; i += 2) {
      const [x, y] = view.toScreen(plan.path[i], plan.path[i + 1]);
      ctx.beginPath();
      ctx.arc(x, y, 3.5, 0, 2 * Math.PI);
      ctx.fill();
    }
  }

  // One label placer for the frame: S and G first, then the node labels, then the overlays' tags.
  const labels = startFrame(s.labelBounds ?? [0, 0, view.width, view.height]);
  for (const p of [scene.start, scene.goal]) {
    const [x, y] = view.toScreen(p[0], p[1]);
    labels.reserve([x - MARKER_R, y - MARKER_R, x + MARKER_R, y + MARKER_R]);
  }
  if (plan && (L.labels || s.overlays.length))
    keepLabelsClear(labels, view, scene, plan, showPath && plan.reachable, !!L.labels);
  if (L.labels) for (const o of s.overlays) o.keepClear?.(labels, view);
  if (plan && L.labels) drawLabels(ctx, view, plan, labels, showPath && plan.reachable);

  for (const o of s.overlays) o(ctx, view);

  // S and G last: no overlay's line or halo covers their letters.
  ctx.setTransform(k, 0, 0, k, 0, 0);
  marker(ctx, view, scene.start, C.start, 'S', s.hover?.kind === 'start');
  marker(ctx, view, scene.goal, C.goal, 'G', s.hover?.kind === 'goal');
}

/**
 * The map's rectangle and, when zoomed in enough to read, its grid.
 * @param {CanvasRenderingContext2D} ctx @param {View} view @param {Scene} scene
 * @param {boolean|undefined} exporting @param {number} px one CSS pixel in world units
 */
function drawWorkspace(ctx, view, scene, exporting, px) {
  const W = scene.width,
    H = scene.height;
  ctx.shadowColor = 'rgba(15, 23, 42, 0.18)';
  ctx.shadowBlur = exporting ? 0 : 12;
  ctx.fillStyle = C.map;
  ctx.fillRect(0, 0, W, H);
  ctx.shadowBlur = 0;
  ctx.shadowColor = 'transparent';
  const step = gridStep(view.scale);
  if (step * view.scale > 12 && !exporting) {
    ctx.beginPath();
    for (let x = step; x < W; x += step) {
      ctx.moveTo(x, 0);
      ctx.lineTo(x, H);
    }
    for (let y = step; y < H; y += step) {
      ctx.moveTo(0, y);
      ctx.lineTo(W, y);
    }
    ctx.strokeStyle = C.grid;
    ctx.lineWidth = px;
    ctx.stroke();
  }
}

/**
 * The detection's picture and its stage layers (binary, edges, boundaries).
 * @param {CanvasRenderingContext2D} ctx @param {View} view
 * @param {DetectionView} det @param {Record<string, boolean>} L @param {number} px
 */
function drawImageStages(ctx, view, det, L, px) {
  ctx.imageSmoothingEnabled = view.scale < 2;
  if (L.image && det.image) ctx.drawImage(det.image, 0, 0, det.width, det.height);
  ctx.imageSmoothingEnabled = false;
  if (L.binary) {
    det.binaryCanvas ??= maskCanvas(det.binary, det.width, det.height, [30, 58, 138, 150]);
    ctx.drawImage(det.binaryCanvas, 0, 0);
  }
  if (L.edges) {
    det.edgesCanvas ??= maskCanvas(det.edges, det.width, det.height, [8, 145, 178, 255]);
    ctx.drawImage(det.edgesCanvas, 0, 0);
  }
  if (L.boundaries) {
    const bp = det.boundaryPoints,
      bo = det.boundaryOffsets;
    ctx.beginPath();
    for (let i = 0; i + 1 < bo.length; i++) {
      const a = bo[i],
        b = bo[i + 1];
      if (b <= a) continue;
      ctx.moveTo(bp[2 * a] + 0.5, bp[2 * a + 1] + 0.5);
      for (let j = a + 1; j < b; j++) ctx.lineTo(bp[2 * j] + 0.5, bp[2 * j + 1] + 0.5);
      ctx.closePath();
    }
    ctx.strokeStyle = C.boundary;
    ctx.lineWidth = 1.6 * px;
    ctx.stroke();
  }
}

/**
 * The scene's obstacles as drawn, and the convex hulls the planner used where they differ.
 * @param {CanvasRenderingContext2D} ctx @param {Scene} scene
 * @param {PlanView|null} plan @param {unknown} overImage a picture layer shows beneath
 * @param {number} px
 */
function drawObstacles(ctx, scene, plan, overImage, px) {
  // Over a picture, let its pixels and the stage layers show through.
  const fill = overImage ? C.obstacleOverImage : C.obstacleFill;
  fillRings(ctx, scene.obstacles, fill);
  fillHoled(ctx, scene.obstacles, fill);
  ctx.strokeStyle = C.obstacleLine;
  ctx.lineWidth = (denseOutlines(plan) ? 1 : 1.5) * px;
  for (const p of scene.obstacles) {
    if (!Array.isArray(p) || p.length < 2) continue;
    ctx.beginPath();
    addRing(ctx, p);
    ctx.stroke();
  }
  if (plan && scene.convexify !== false && plan.reshaped.some((r) => r)) {
    // The hulls and merged shapes the planner used, where they differ from the drawing.
    ctx.strokeStyle = 'rgba(30, 41, 59, 0.55)';
    ctx.setLineDash([3 * px, 3 * px]);
    ctx.lineWidth = px;
    eachPoly(ctx, plan.obstacles.xy, plan.obstacles.offsets, () => ctx.stroke(), plan.reshaped);
    ctx.setLineDash([]);
  }
}

/**
 * The forbidden segments (dashed) and the visibility graph's edges, each capped by the one
 * rule of dense layers (dense.js), whose notes go to `notes`.
 * @param {CanvasRenderingContext2D} ctx @param {View} view @param {PlanView} plan
 * @param {Record<string, boolean>} L @param {number} px @param {string[]} notes
 */
function drawGraph(ctx, view, plan, L, px, notes) {
  const capped = (/** @type {string} */ name, /** @type {Uint32Array} */ all) => {
    const c = capNearest(plan.nodes, all, view);
    if (c.pairs !== all) notes.push(capNote(name, c.pairs.length / 2, c.total));
    return c.pairs;
  };
  if (L.forbidden && plan.forbidden && plan.forbidden.length) {
    pairsPath(ctx, plan.nodes, capped('Forbidden paths', plan.forbidden));
    ctx.strokeStyle = C.forbidden;
    ctx.lineWidth = px;
    ctx.lineCap = 'butt';
    ctx.setLineDash([4 * px, 4 * px]);
    ctx.stroke();
    ctx.setLineDash([]);
    ctx.lineCap = 'round';
  }
  if (L.visibility && plan.visible.length) {
    pairsPath(ctx, plan.nodes, capped('Visibility graph', plan.visible));
    ctx.strokeStyle = C.visible;
    ctx.lineWidth = px;
    ctx.lineCap = 'butt'; // thousands of thin segments: square ends are cheaper and look the same
    ctx.stroke();
    ctx.lineCap = 'round';
  }
}

/**
 * The shortest path over a halo, and the car-like smoothed path when there is one.
 * @param {CanvasRenderingContext2D} ctx @param {PlanView} plan @param {number} px
 */
function drawPath(ctx, plan, px) {
  ctx.beginPath();
  ctx.moveTo(plan.path[0], plan.path[1]);
  for (let i = 2; i + 1 < plan.path.length; i += 2) ctx.lineTo(plan.path[i], plan.path[i + 1]);
  ctx.strokeStyle = C.halo;
  ctx.lineWidth = 8 * px;
  ctx.stroke();
  const smooth = plan.smoothed && plan.smoothed.length >= 4 ? plan.smoothed : null;
  ctx.strokeStyle = C.path;
  ctx.lineWidth = (smooth ? 2 : 4.5) * px;
  if (smooth) ctx.setLineDash([6 * px, 5 * px]);
  ctx.stroke();
  ctx.setLineDash([]);
  if (smooth) {
    // The car-like path: straight runs joined by arcs no tighter than R_min.
    ctx.beginPath();
    ctx.moveTo(smooth[0], smooth[1]);
    for (let i = 2; i + 1 < smooth.length; i += 2) ctx.lineTo(smooth[i], smooth[i + 1]);
    ctx.strokeStyle = C.halo;
    ctx.lineWidth = 8 * px;
    ctx.stroke();
    ctx.strokeStyle = C.path;
    ctx.lineWidth = 4.5 * px;
    ctx.stroke();
  }
}

/** Each detection's scene corners when it was first drawn (the scene it made). */
const detectedCorners = new WeakMap();

/**
 * Whether the scene's corners changed since the detection made them (an obstacle moved,
 * reshaped, added or removed): then the turning-point layer shows the detection as it
 * was, and says so. Undo back to the detected map makes it current again.
 * @param {Scene} scene @param {ArrayLike<number>} tp the detection's turning points (its identity)
 */
function asDetected(scene, tp) {
  const corners = scene.obstacles.map((o) => outerRing(o).join(';')).join('|');
  const first = detectedCorners.get(/** @type {object} */ (tp));
  if (first === undefined) detectedCorners.set(/** @type {object} */ (tp), corners);
  return first !== undefined && first !== corners;
}

/**
 * The detected turning points, circled in screen space (centres of their pixels); faded
 * and labelled "as detected" when the map was edited since (`stale`), so the rings at the
 * old places do not read as a second shape.
 * @param {CanvasRenderingContext2D} ctx @param {View} view @param {ArrayLike<number>} tp @param {boolean} stale
 */
function drawTurningPoints(ctx, view, tp, stale) {
  ctx.save();
  if (stale) {
    ctx.globalAlpha = 0.45;
    ctx.setLineDash([3, 3]);
  }
  ctx.beginPath();
  for (let i = 0; i + 1 < tp.length; i += 2) {
    const [x, y] = view.toScreen(tp[i] + 0.5, tp[i + 1] + 0.5);
    ctx.moveTo(x + 5.5, y);
    ctx.arc(x, y, 5.5, 0, 2 * Math.PI);
  }
  ctx.strokeStyle = C.halo;
  ctx.lineWidth = 4;
  ctx.stroke();
  ctx.strokeStyle = C.turning;
  ctx.lineWidth = 2;
  ctx.stroke();
  ctx.restore();
  if (stale && tp.length >= 2) {
    // The tag beside the first ring: what these rings are.
    const [x, y] = view.toScreen(tp[0] + 0.5, tp[1] + 0.5);
    ctx.font = '12px system-ui, sans-serif';
    ctx.textAlign = 'left';
    ctx.textBaseline = 'middle';
    const t = 'turning points as detected (the map was edited since)';
    const w = ctx.measureText(t).width + 6;
    // Right of the ring, or left of it where the view ends first (never cut off at its edge).
    const left = x + 9 + w > view.width ? Math.max(0, x - 9 - w) : x + 9;
    const top = Math.min(Math.max(y - 8, 0), view.height - 16);
    ctx.fillStyle = C.halo;
    ctx.fillRect(left, top, w, 16);
    ctx.fillStyle = C.turning;
    ctx.fillText(t, left + 3, top + 8);
  }
}

/** @param {number} scale */
function gridStep(scale) {
  const target = 40 / scale;
  const p = Math.pow(10, Math.floor(Math.log10(target)));
  for (const m of [1, 2, 5, 10]) if (m * p >= target) return m * p;
  return 10 * p;
}

/** @param {CanvasRenderingContext2D} ctx @param {View} view @param {RenderState} s */
function drawHandles(ctx, view, s) {
  // A wall with rooms ({outer, holes}) shows its outer ring's handles.
  const obs = s.scene.obstacles.map(outerRing);
  let total = 0;
  for (const p of obs) total += p.length;
  const showAll = total <= 60 && !s.detection;
  const hoverObstacle = s.hover && (s.hover.kind === 'vertex' || s.hover.kind === 'obstacle') ? s.hover.index : -1;
  for (let i = 0; i < obs.length; i++) {
    const selected = i === s.selected;
    if (selected) {
      ctx.beginPath();
      for (const [x, y] of obs[i]) {
        const [sx, sy] = view.toScreen(x, y);
        ctx.lineTo(sx, sy);
      }
      ctx.closePath();
      ctx.strokeStyle = C.select;
      ctx.lineWidth = 2.5;
      ctx.setLineDash([6, 4]);
      ctx.stroke();
      ctx.setLineDash([]);
    }
    if (!(showAll || selected || i === hoverObstacle)) continue;
    for (let j = 0; j < obs[i].length; j++) {
      const [sx, sy] = view.toScreen(obs[i][j][0], obs[i][j][1]);
      const hot = s.hover?.kind === 'vertex' && s.hover.index === i && s.hover.vertex === j;
      ctx.beginPath();
      ctx.rect(sx - (hot ? 5 : 3.5), sy - (hot ? 5 : 3.5), hot ? 10 : 7, hot ? 10 : 7);
      ctx.fillStyle = hot ? C.select : C.handle;
      ctx.fill();
      ctx.strokeStyle = selected || hot ? C.select : C.obstacleLine;
      ctx.lineWidth = 1.5;
      ctx.stroke();
    }
  }
  if (s.draft && s.draft.length) {
    ctx.beginPath();
    for (const [x, y] of s.draft) {
      const [sx, sy] = view.toScreen(x, y);
      ctx.lineTo(sx, sy);
    }
    if (s.draftCursor) {
      const [sx, sy] = view.toScreen(s.draftCursor[0], s.draftCursor[1]);
      ctx.lineTo(sx, sy);
    }
    ctx.strokeStyle = C.select;
    ctx.lineWidth = 2;
    ctx.setLineDash([6, 4]);
    ctx.stroke();
    ctx.setLineDash([]);
    for (let j = 0; j < s.draft.length; j++) {
      const [sx, sy] = view.toScreen(s.draft[j][0], s.draft[j][1]);
      ctx.beginPath();
      ctx.arc(sx, sy, j === 0 ? 6 : 4, 0, 2 * Math.PI);
      ctx.fillStyle = j === 0 ? C.select : C.handle;
      ctx.fill();
      ctx.strokeStyle = C.select;
      ctx.stroke();
    }
  }
}

/** Half the S/G marker's box (its disc and halo, 12.5 px). */
const MARKER_R = 13;
/**
 * Above this many nodes only the path's nodes are labelled: the rest would be a blur, and
 * placing them costs a drag frame several milliseconds (the dense layers' threshold too).
 */
export const LABEL_ALL_NODES = 300;
/** Outlines of more segments than this are not kept clear of labels (a drag frame's budget). */
const CLEAR_SEGMENTS = 4000;

/**
 * The lines labels must not hide: the path and, with the node labels on a map small enough,
 * the obstacles' and the band's outlines (screen px; a frame without node labels, only the
 * teaching tags, skips the outlines: a drag frame on a large map must not pay for them).
 * @param {import('./labels.js').Labels} labels @param {View} view @param {Scene} scene
 * @param {PlanView} plan @param {boolean} path whether the path is drawn @param {boolean} outlines
 */
function keepLabelsClear(labels, view, scene, plan, path, outlines) {
  /** @param {ArrayLike<number>} xy @param {number} a @param {number} b @param {boolean} closed */
  const run = (xy, a, b, closed) => {
    for (let j = a; j + 1 < b; j++) {
      const [x0, y0] = view.toScreen(xy[2 * j], xy[2 * j + 1]);
      const [x1, y1] = view.toScreen(xy[2 * j + 2], xy[2 * j + 3]);
      labels.avoid(x0, y0, x1, y1);
    }
    if (closed && b - a > 2) {
      const [x0, y0] = view.toScreen(xy[2 * (b - 1)], xy[2 * (b - 1) + 1]);
      const [x1, y1] = view.toScreen(xy[2 * a], xy[2 * a + 1]);
      labels.avoid(x0, y0, x1, y1);
    }
  };
  if (path && plan.path.length >= 4) run(plan.path, 0, plan.path.length / 2, false);
  const o = plan.inflated;
  if (!outlines || o.xy.length / 2 > CLEAR_SEGMENTS) return;
  for (let i = 0; i + 1 < o.offsets.length; i++) run(o.xy, o.offsets[i], o.offsets[i + 1], true);
  for (const p of scene.obstacles) {
    const ring = outerRing(p);
    if (ring.length > 1) run(ring.flat(), 0, ring.length, true);
  }
}

/**
 * The node labels D1…Dk, each at the first free spot around its node (labels.js): the
 * path's nodes first, then the others in order; above LABEL_ALL_NODES nodes, the path's
 * only. A label with no free spot is left out (the placer counts it).
 * @param {CanvasRenderingContext2D} ctx @param {View} view @param {PlanView} plan
 * @param {import('./labels.js').Labels} labels @param {boolean} pathShown
 */
function drawLabels(ctx, view, plan, labels, pathShown) {
  const n = plan.nodes.length / 2;
  const at = (/** @type {number} */ i) => view.toScreen(plan.nodes[2 * i], plan.nodes[2 * i + 1]);
  // Every node's dot stays visible.
  for (let i = 0; i < n && n <= LABEL_ALL_NODES; i++) {
    const [x, y] = at(i);
    labels.reserve([x - 2.5, y - 2.5, x + 2.5, y + 2.5]);
  }
  const onPath = pathShown ? Array.from(plan.pathNodes ?? []) : [];
  const order = [...new Set([...onPath, 0, n - 1])];
  if (n <= LABEL_ALL_NODES) for (let i = 0; i < n; i++) order.push(i);
  ctx.font = '600 11px system-ui, sans-serif';
  ctx.textBaseline = 'bottom';
  ctx.lineWidth = 3;
  ctx.strokeStyle = C.halo;
  ctx.fillStyle = '#0f172a';
  const done = new Set();
  // "D" and digits: one width per length (digits are as wide as each other), measured once.
  /** @type {number[]} */
  const widths = [];
  for (const i of order) {
    if (done.has(i) || i < 0 || i >= n) continue;
    done.add(i);
    const [x, y] = at(i);
    const t = `D${i + 1}`;
    widths[t.length] ??= Math.max(ctx.measureText(t).width, ctx.measureText(`D${'8'.repeat(t.length - 1)}`).width) + 4;
    const box = labels.place(x, y, widths[t.length], 14, i === 0 || i === n - 1 ? MARKER_R + 1 : 5);
    if (!box) continue;
    ctx.strokeText(t, box[0] + 2, box[3] - 1);
    ctx.fillText(t, box[0] + 2, box[3] - 1);
  }
}

/** @param {CanvasRenderingContext2D} ctx @param {View} view @param {number[]} p @param {string} color @param {string} letter @param {boolean} hot */
function marker(ctx, view, p, color, letter, hot) {
  const [x, y] = view.toScreen(p[0], p[1]);
  const r = hot ? 12 : 10;
  ctx.beginPath();
  ctx.arc(x, y, r + 2.5, 0, 2 * Math.PI);
  ctx.fillStyle = C.halo;
  ctx.fill();
  ctx.beginPath();
  ctx.arc(x, y, r, 0, 2 * Math.PI);
  ctx.fillStyle = color;
  ctx.fill();
  ctx.fillStyle = '#fff';
  ctx.font = '700 12px system-ui, sans-serif';
  ctx.textAlign = 'center';
  ctx.textBaseline = 'middle';
  ctx.fillText(letter, x, y + 0.5);
  ctx.textAlign = 'start';
}
