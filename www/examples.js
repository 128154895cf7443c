// @ts-check
// The example maps. Coordinates are in the pixel-area frame, y down, except the paper's
// Figure 9, which keeps the paper's units and orientation (y up, the scene's
// "units":"paper","y_up":true). They are copied here (not read from anywhere at
// run time) so the site stands alone.

/**
 * @typedef {import('./types.js').Vehicle} Vehicle
 * @typedef {import('./types.js').Scene} Scene
 * @typedef {{id:string, label:string, scene?:Scene, image?:{width:number, height:number, polygons:number[][][]}, note:string}} Example
 */

/** A small indoor robot: R_min ≈ 0.41 m, L_min ≈ 0.38 m ≈ 7.5 px at 5 cm per pixel. */
export const DEFAULT_VEHICLE = Object.freeze({
  wheelbase_m: 0.5,
  tread_m: 0.3,
  max_steer_deg: 35,
  length_m: 0.6,
  width_m: 0.4,
  turn_angle_deg: 90,
});
export const DEFAULT_SCALE = 0.05;

/** The paper's vehicle (section "Vehicle turning limit"): R_min ≈ 2.47 m. */
export const PAPER_VEHICLE = Object.freeze({
  wheelbase_m: 1.5,
  tread_m: 0.75,
  max_steer_deg: 25,
  length_m: 2.0,
  width_m: 1.0,
  turn_angle_deg: 90,
});

/**
 * A regular polygon as the paper's GUI places it: centre, radius (circumradius), sides;
 * the first vertex points up the screen (towards −y, or +y on a map with y up).
 * @param {number} cx @param {number} cy @param {number} r @param {number} sides @param {boolean} [yUp]
 * @returns {number[][]}
 */
export function regularPolygon(cx, cy, r, sides, yUp = false) {
  const out = [];
  for (let i = 0; i < sides; i++) {
    const a = (yUp ? Math.PI / 2 : -Math.PI / 2) + (2 * Math.PI * i) / sides;
    out.push([round2(cx + r * Math.cos(a)), round2(cy + r * Math.sin(a))]);
  }
  return out;
}

/** @param {number} v */
function round2(v) {
  return Math.round(v * 100) / 100;
}

/**
 * A scene with the app's default settings.
 * @param {Partial<Scene> & {width:number, height:number, start:number[], goal:number[], obstacles:number[][][]}} s
 * @returns {Scene}
 */
export function makeScene(s) {
  return {
    convexify: true,
    vehicle: { ...DEFAULT_VEHICLE },
    scale_m_per_px: DEFAULT_SCALE,
    visibility: 'exact',
    search: 'dijkstra',
    ...s,
    version: 1,
  };
}

/** The paper's figures: its own units, y up, no pixels. */
const PAPER = /** @type {const} */ ({ units: 'paper', y_up: true });

/**
 * Case 2 of the paper's GUI in its own units and orientation (tests/data/case2a.json): a
 * 25 × 25 workspace, y up, the triangle, pentagon and hexagon by centre and radius with a
 * corner pointing up, start (0, 0), goal (25, 25), no band.
 * @returns {Scene}
 */
export function case2Paper() {
  return makeScene({
    width: 25,
    height: 25,
    start: [0, 0],
    goal: [25, 25],
    obstacles: [
      regularPolygon(10, 5, 3, 3, true),
      regularPolygon(15, 15, 3, 5, true),
      regularPolygon(20, 20, 2, 6, true),
    ],
    margin: 0,
    ...PAPER,
  });
}

// Case 2 drawn at 20 px a unit, y down: the boot map, to edit in pixels with the default
// vehicle's band (the app's editing tests are written in these coordinates).
const U = 20;
/** @returns {Scene} */
export function case2() {
  return makeScene({
    width: 25 * U,
    height: 25 * U,
    start: [0, 0],
    goal: [25 * U, 25 * U],
    obstacles: [
      regularPolygon(10 * U, 5 * U, 3 * U, 3),
      regularPolygon(15 * U, 15 * U, 3 * U, 5),
      regularPolygon(20 * U, 20 * U, 2 * U, 6),
    ],
  });
}

/**
 * Figure 9, the paper's worked example, exactly as the paper draws it (tests/data/figure9.json):
 * D2 = (5, 5), no safety band, path D1 → D7 → D13 → D12 → D14 of length 37.43. At this scale the
 * paper's unit x steps are its own, so its test cuts O2's corner (37.24).
 * @returns {Scene}
 */
function figure9() {
  return makeScene({
    width: 25,
    height: 25,
    start: [0, 0],
    goal: [25, 25],
    obstacles: [
      [
        [5, 5],
        [3, 9],
        [5, 13],
        [10, 13],
        [12, 9],
        [10, 5],
      ],
      [
        [14, 15],
        [13, 16],
        [17, 23],
        [19, 23],
        [23, 16],
        [22, 15],
      ],
    ],
    margin: 0,
    ...PAPER,
  });
}

/** True vertices of the paper's Table 1 (5 polygons, 320×240). */
export const TABLE1 = [
  [
    [31, 23],
    [31, 75],
    [131, 75],
    [131, 23],
  ],
  [
    [215, 59],
    [215, 113],
    [299, 113],
    [299, 59],
  ],
  [
    [153, 84],
    [112, 125],
    [153, 166],
    [194, 125],
  ],
  [
    [254, 135],
    [205, 170],
    [224, 227],
    [283, 226],
    [302, 170],
  ],
  [
    [41, 158],
    [41, 226],
    [110, 226],
    [110, 157],
  ],
];

/** True vertices ("Actual") of the paper's Table 2 (5 stars, 1024×768). */
export const TABLE2 = [
  [
    [733, 41],
    [698, 149],
    [583, 150],
    [676, 218],
    [641, 328],
    [734, 260],
    [827, 327],
    [791, 218],
    [884, 150],
    [769, 150],
  ],
  [
    [149, 54],
    [132, 84],
    [96, 85],
    [113, 114],
    [96, 146],
    [132, 146],
    [149, 176],
    [166, 146],
    [202, 146],
    [185, 117],
    [202, 85],
    [166, 84],
  ],
  [
    [404, 158],
    [382, 196],
    [337, 197],
    [359, 235],
    [337, 274],
    [382, 275],
    [404, 314],
    [426, 276],
    [471, 275],
    [451, 239],
    [471, 199],
    [427, 197],
  ],
  [
    [245, 361],
    [203, 488],
    [65, 491],
    [176, 572],
    [134, 700],
    [244, 622],
    [355, 702],
    [315, 570],
    [424, 491],
    [287, 491],
  ],
  [
    [758, 381],
    [706, 432],
    [631, 433],
    [631, 507],
    [579, 559],
    [631, 611],
    [631, 685],
    [706, 686],
    [757, 737],
    [809, 686],
    [884, 685],
    [884, 611],
    [936, 559],
    [885, 508],
    [884, 433],
    [810, 433],
  ],
];

/** Staggered walls: the path has to weave. */
function maze() {
  const walls = [];
  for (let i = 0; i < 5; i++) {
    const x = 100 + i * 100;
    walls.push(
      i % 2 === 0
        ? [
            [x, 0],
            [x + 24, 0],
            [x + 24, 290],
            [x, 290],
          ]
        : [
            [x, 110],
            [x + 24, 110],
            [x + 24, 400],
            [x, 400],
          ],
    );
  }
  // Bounded: the walls reach the map's top and bottom edges, and the path must weave
  // through the gaps, not slip round the walls' ends outside the map (issue 11).
  return makeScene({ width: 700, height: 400, start: [40, 200], goal: [660, 200], obstacles: walls, bounded: true });
}

/** A U whose cup holds the start: with convex hulls there is no way out, exactly there is. */
function concaveU() {
  return makeScene({
    width: 520,
    height: 400,
    start: [300, 200],
    goal: [50, 200],
    obstacles: [
      [
        [150, 80],
        [400, 80],
        [400, 130],
        [210, 130],
        [210, 270],
        [400, 270],
        [400, 320],
        [150, 320],
      ],
    ],
    convexify: false,
  });
}

// ---- floor plan (helper `holes`) -------------------------------------------------------

/**
 * A floor plan: four rooms behind 8-px walls, 40-px doors, furniture and a 12-px pillar.
 * Drawn as wall rectangles (the editor edits simple polygons); where they meet they act
 * as one wall around free rooms, exactly as a scene-v2 obstacle with holes does.
 * @returns {Scene}
 */
function floorPlan() {
  /** @param {number} x0 @param {number} y0 @param {number} x1 @param {number} y1 */
  const r = (x0, y0, x1, y1) => [
    [x0, y0],
    [x1, y0],
    [x1, y1],
    [x0, y1],
  ];
  return makeScene({
    width: 600,
    height: 400,
    start: [60, 330],
    goal: [540, 60],
    obstacles: [
      r(20, 20, 580, 28),
      r(20, 372, 580, 380),
      r(20, 20, 28, 380),
      r(572, 20, 580, 380),
      r(220, 28, 228, 160),
      r(220, 200, 228, 372),
      r(400, 28, 408, 280),
      r(400, 320, 408, 372),
      r(408, 190, 480, 198),
      r(520, 190, 572, 198),
      r(80, 100, 160, 150),
      r(260, 250, 360, 290),
      r(440, 300, 540, 330),
      r(305, 120, 317, 132),
    ],
    convexify: false,
  });
}

/** @type {Example[]} */
export const EXAMPLES = [
  {
    id: 'case2',
    label: 'Case 2 in pixels',
    scene: case2(),
    note: 'The paper’s GUI case at 20 px a unit (y down), with a small robot’s safety band: triangle, pentagon and hexagon by centre and radius.',
  },
  {
    id: 'case2-paper',
    label: 'Case 2 (paper)',
    scene: case2Paper(),
    note: 'The paper’s GUI case in its own units (y up), no safety band: triangle, pentagon and hexagon by centre and radius.',
  },
  {
    id: 'figure9',
    label: 'Figure 9',
    scene: figure9(),
    note: 'The paper’s worked example in its own units (y up), no safety band: path D1 → D7 → D13 → D12 → D14, length 37.43.',
  },
  {
    id: 'table1',
    label: 'Table 1 polygons',
    note: 'An image rendered from Table 1’s true vertices, then detected.',
    image: { width: 320, height: 240, polygons: TABLE1 },
  },
  {
    id: 'table2',
    label: 'Table 2 stars',
    note: 'An image rendered from Table 2’s true vertices (5 stars), then detected.',
    image: { width: 1024, height: 768, polygons: TABLE2 },
  },
  {
    id: 'maze',
    label: 'Maze of staggered walls',
    scene: maze(),
    note: 'Five staggered walls: the path weaves between them.',
  },
  {
    id: 'concave-u',
    label: 'Concave U',
    scene: concaveU(),
    note: 'Exact concave planning: the start sits inside the U’s cup.',
  },
  // Helper `holes`: a floor plan (issue 11, item 7).
  {
    id: 'floor-plan',
    label: 'Floor plan',
    scene: floorPlan(),
    note: 'Rooms behind walls, doors wider than the band, furniture and a pillar: the path goes room to room.',
  },
];

/**
 * Start and goal for a map detected from an image, by example id.
 * @type {Record<string, {start:number[], goal:number[]}>}
 */
export const IMAGE_ENDPOINTS = {
  table1: { start: [8, 120], goal: [312, 124] },
  table2: { start: [20, 384], goal: [1004, 384] },
};

/** @param {string} id */
export function exampleById(id) {
  return EXAMPLES.find((e) => e.id === id);
}

/** A deep copy of a scene (scenes are plain JSON). @param {Scene} s @returns {Scene} */
export function cloneScene(s) {
  return JSON.parse(JSON.stringify(s));
}
