/**
 * The outboard motor hung on the transom, and its tiller. The motor and tiller steer about the
 * vertical axis through x = 0 and the motor's minimum z, the clamp bracket's face on the
 * transom (see buildMotor).
 */
import { Mesh, merge } from './mesh.mjs';
import { box8, loft, revolve, superellipsoid } from './shapes.mjs';
import { len, sub } from './vec.mjs';
import { hullZ } from './hull-lines.mjs';
import { PART } from './parts.mjs';

/** Where the motor's parts sit (metres, boat frame). */
export const MOTOR = {
  clampTopY: 0.42, // just under the rail
  clampBotY: 0.2,
  clampBackZ: 2.44,
  clampHalfX: 0.08,
  shaftZ: 2.5, // leg centre line
  propAxisY: -0.4, // gearcase / propeller axis
  propZ: 2.7, // blade centre plane
  propR: 0.125, // diameter 0.25
  propPitch: 0.25,
};
export const transomFaceZ = (y) => hullZ(1, y); // aft face of the transom at height y

/** The motor: clamp bracket, tilt tube, cowling, leg, anti-ventilation plate, gearcase and skeg. */
export function buildMotor() {
  const parts = [];
  // clamp bracket: its front face lies on the raked transom; its lower front edge is the
  // motor's minimum z (the steering pivot)
  {
    const m = new Mesh('clamp');
    const c = [];
    for (let i = 0; i < 8; i++) {
      const y = i & 2 ? MOTOR.clampTopY : MOTOR.clampBotY;
      const x = i & 1 ? MOTOR.clampHalfX : -MOTOR.clampHalfX;
      c.push([x, y, i & 4 ? MOTOR.clampBackZ : transomFaceZ(y)]);
    }
    box8(m, c);
    parts.push(m.closed());
  }
  // tilt tube across the top of the bracket
  const tube = [[0, 0], [0.002, 0.015], [0.006, 0.018], [0.204, 0.018], [0.208, 0.015], [0.21, 0]];
  parts.push(revolve('tilt_tube', [-0.105, 0.4, 2.33], [1, 0, 0], [0, 1, 0], tube, 10));
  // cowling (powerhead): rounded box 0.35 × 0.32 × 0.45, a little narrower at the top
  parts.push(
    superellipsoid('cowling', [0, 0.66, 2.565], [0.175, 0.16, 0.225], 0.4, 0.35, 10, 20, (yRel) => 1 - 0.08 * yRel),
  );
  // lower cowl, swivel/midsection and leg (shaft housing), one loft from inside the cowling down
  // into the gearcase; egg-shaped sections, blunt forward and longer aft
  const sz = MOTOR.shaftZ;
  parts.push(
    loft(
      'leg',
      [
        { y: 0.56, cz: 2.565, hx: 0.15, hzF: 0.19, hzA: 0.19, n: 3 },
        { y: 0.5, cz: 2.56, hx: 0.15, hzF: 0.19, hzA: 0.19, n: 3 },
        { y: 0.42, cz: 2.55, hx: 0.12, hzF: 0.15, hzA: 0.16, n: 2.6 },
        { y: 0.32, cz: 2.53, hx: 0.075, hzF: 0.11, hzA: 0.12, n: 2.2 },
        { y: 0.22, cz: sz + 0.01, hx: 0.05, hzF: 0.09, hzA: 0.11, n: 2 },
        { y: 0.0, cz: sz, hx: 0.046, hzF: 0.085, hzA: 0.105, n: 2 },
        { y: -0.25, cz: sz, hx: 0.042, hzF: 0.08, hzA: 0.1, n: 2 },
        { y: -0.385, cz: sz, hx: 0.034, hzF: 0.08, hzA: 0.1, n: 2 },
      ],
      16,
    ),
  );
  // anti-ventilation plate over the propeller
  parts.push(superellipsoid('av_plate', [0, -0.262, 2.575], [0.105, 0.006, 0.16], 0.3, 0.5, 4, 16));
  // gearcase torpedo on the propeller axis
  const gear = [
    [2.36, 0], [2.364, 0.02], [2.373, 0.032], [2.39, 0.043], [2.42, 0.051], [2.46, 0.055], [2.52, 0.053],
    [2.58, 0.048], [2.63, 0.042], [2.665, 0.038], [2.668, 0],
  ];
  parts.push(revolve('gearcase', [0, MOTOR.propAxisY, 0], [0, 0, 1], [1, 0, 0], gear, 16));
  // skeg under the gearcase, swept back
  parts.push(
    loft(
      'skeg',
      [
        { y: -0.43, cz: 2.53, hx: 0.011, hzF: 0.075, hzA: 0.055, n: 2 },
        { y: -0.5, cz: 2.565, hx: 0.009, hzF: 0.05, hzA: 0.04, n: 2 },
        { y: -0.565, cz: 2.595, hx: 0.007, hzF: 0.03, hzA: 0.025, n: 2 },
      ],
      10,
    ),
  );
  return merge(PART.motor, parts);
}

/** The tiller: a tapered arm from inside the cowling's front, forward to a grip. */
export function buildTiller() {
  // from inside the cowling's front, 0.70 m forward and 7 cm up, ending in a grip
  const a = [0, 0.55, 2.4];
  const b = [0, 0.62, 1.7];
  const dir = sub(b, a);
  const L = len(dir);
  const prof = [
    [0, 0], [0.004, 0.03], [0.01, 0.032], [0.1, 0.031], [0.4, 0.022], [0.55, 0.019], [0.556, 0.024],
    [L - 0.02, 0.024], [L - 0.008, 0.019], [L, 0],
  ];
  return merge(PART.tiller, [revolve('tiller', a, dir, [1, 0, 0], prof, 12)]);
}
