import { clamp, wrapAngle } from '../math/scalar.ts';
import type { BoatState } from '../types.ts';
import { describeValue, numberIn, objectArg, type Range } from '../validate.ts';
import type { HullShape } from '../sim/hull.ts';
import { Buoyancy, PROBE_POINTS } from './buoyancy.ts';


export const BOAT_FIELDS = ['x', 'z', 'headingRad', 'speedMps', 'throttle', 'rudder'] as const;
/** What the water decides: read, never set. */
export const BOAT_READ_ONLY = ['heaveM', 'pitchRad', 'rollRad'] as const;

/**
 * What setBoat accepts. Positions: a 2 000 km square, where float32 render origins still keep
 * millimetres. Speed: up to twice the boat's top speed (12.3 m/s) ahead and 10 m/s astern; the
 * hull then moves under one 0.5 m sim cell per 1/60 s step, as the forcing assumes.
 */
export const BOAT_RANGES: Record<(typeof BOAT_FIELDS)[number], Range> = {
  x: { min: -1e6, max: 1e6, unit: 'm' },
  z: { min: -1e6, max: 1e6, unit: 'm' },
  headingRad: { min: -1e4, max: 1e4, unit: 'rad' },
  speedMps: { min: -10, max: 25, unit: 'm/s' },
  throttle: { min: -1, max: 1 },
  rudder: { min: -1, max: 1 },
};

/** Tuning of the dynamics; the defaults give a ~4.6 m outboard skiff. */
export const BOAT_TUNING = {
  /** Thrust at full throttle over mass (m/s²). */
  thrustAccel: 3.2,
  /** Astern thrust relative to ahead. */
  asternFactor: 0.4,
  /** Linear and quadratic drag (1/s and 1/m): top speed ≈ 12.3 m/s (24 kn) at full throttle. */
  dragLinear: 0.06,
  dragQuadratic: 0.016,
  /** Yaw rate per unit rudder per m/s of speed (rad/m): full rudder at 12 m/s ≈ 0.8 rad/s. */
  turnPerMetre: 0.066,
  /** Turn rate stops growing past this speed (a planing hull does not pivot faster). */
  turnSpeedCapMps: 12,
  /** Roll into the turn per (rad/s × m/s), and its limit. */
  bankPerTurn: 0.035,
  maxBankRad: 0.22,
  /** Bow lift at full planing speed. */
  maxTrimRad: 0.07,
} as const;

/** Full state, the public part plus what only the renderer needs. */
export class Boat implements BoatState {
  x = 0;
  z = 0;
  headingRad = 0;
  speedMps = 0;
  throttle = 0;
  rudder = 0;
  /** Bank into a turn (positive: starboard side down). */
  bankRad = 0;
  /** Bow-up trim with speed. */
  trimRad = 0;
  /** How the water carries the hull: heave, and pitch and roll on top of trim and bank. */
  readonly buoyancy = new Buoyancy();
  /** The probe points' world positions for the pose now (buoyancy.ts's points), reused. */
  readonly probeX = new Float64Array(PROBE_POINTS);
  readonly probeZ = new Float64Array(PROBE_POINTS);
  /** Propeller angle about its shaft (rad), for the renderer. */
  propellerRad = 0;
  /** Yaw rate of the last step (rad/s). */
  yawRate = 0;

  /**
   * Sets any of the public fields, all or none: every value is checked against BOAT_RANGES
   * before any is applied.
   * @throws {TypeError} for a non-object, an unknown field or a non-number; {RangeError} for a
   *   value outside its range.
   */
  set(state: unknown): void {
    // The water's fields are taken and ignored, so a state read from `boat` can be given back
    // whole (<wake-field> does on a rebuild); they must still be numbers.
    let given = state;
    if (state !== null && typeof state === 'object' && !Array.isArray(state)) {
      const rest: Record<string, unknown> = { ...(state as Record<string, unknown>) };
      for (const field of BOAT_READ_ONLY) {
        const v = rest[field];
        if (v !== undefined && (typeof v !== 'number' || !Number.isFinite(v))) {
          throw new TypeError(`setBoat: ${field} is read-only (the water decides it) and, when given back, must be a finite number (got ${describeValue(v)}).`);
        }
        delete rest[field];
      }
      given = rest;
    }
    const s = objectArg<BoatState>('setBoat', 'state', given, BOAT_FIELDS);
    const next: BoatState = this.public();
    for (const field of BOAT_FIELDS) {
      const v = s[field];
      if (v !== undefined) next[field] = numberIn('setBoat', field, v, BOAT_RANGES[field]);
    }
    this.x = next.x;
    this.z = next.z;
    this.headingRad = wrapAngle(next.headingRad);
    this.speedMps = next.speedMps;
    this.throttle = next.throttle;
    this.rudder = next.rudder;
  }

  /** One fixed step of the dynamics. */
  step(dt: number): void {
    const t = BOAT_TUNING;
    const thrust = this.throttle >= 0 ? this.throttle * t.thrustAccel : this.throttle * t.thrustAccel * t.asternFactor;
    const v = this.speedMps;
    const drag = t.dragLinear * v + t.dragQuadratic * v * Math.abs(v);
    this.speedMps = v + (thrust - drag) * dt;
    // The rudder only bites with water flowing past it: the rate grows with speed and changes
    // sign going astern, so the boat cannot turn on the spot.
    const sv = clamp(this.speedMps, -t.turnSpeedCapMps, t.turnSpeedCapMps);
    this.yawRate = -this.rudder * t.turnPerMetre * sv;
    this.headingRad = wrapAngle(this.headingRad + this.yawRate * dt);
    const fx = -Math.sin(this.headingRad);
    const fz = -Math.cos(this.headingRad);
    this.x += fx * this.speedMps * dt;
    this.z += fz * this.speedMps * dt;
    // Bank into the turn (a left turn, yawRate > 0, lowers the port side) and lift the bow
    // with speed, both eased so they do not snap.
    const bankTarget = clamp(-this.yawRate * Math.abs(this.speedMps) * t.bankPerTurn, -t.maxBankRad, t.maxBankRad);
    const s = Math.max(0, this.speedMps) / 12;
    const trimTarget = t.maxTrimRad * Math.min(1, s * 1.6) * (1 - 0.35 * Math.max(0, s - 0.6));
    const ease = 1 - Math.exp(-dt * 3);
    this.bankRad += (bankTarget - this.bankRad) * ease;
    this.trimRad += (trimTarget - this.trimRad) * ease;
    // Propeller: up to ~40 rev/s at full throttle (a visual rate, not a physical one).
    this.propellerRad = (this.propellerRad + this.throttle * 250 * dt) % (Math.PI * 2);
  }

  /**
   * Rides the water: `heights` (m) under the probe points as `placeProbes()` put them. Heave,
   * and pitch and roll about the trim and bank, follow it (buoyancy.ts).
   */
  ride(heights: ArrayLike<number>, dt: number): void {
    this.buoyancy.step(heights, dt);
  }

  /** Puts the probe points (probeX, probeZ) under the hull where it is now. */
  placeProbes(): void {
    const b = this.buoyancy;
    const c = Math.cos(this.headingRad), s = Math.sin(this.headingRad);
    for (let i = 0; i < PROBE_POINTS; i++) {
      // forward = (−sin h, −cos h), starboard = (cos h, −sin h) (src/sim/hull.ts).
      const f = b.forward[i]!, st = b.starboard[i]!;
      this.probeX[i] = this.x - f * s + st * c;
      this.probeZ[i] = this.z - f * c - st * s;
    }
  }

  /** The hull the probe points spread over. */
  setHull(hull: HullShape): void {
    this.buoyancy.setHull(hull);
  }

  /** Rise above the calm waterline (m). */
  get heaveM(): number {
    return this.buoyancy.heaveM;
  }

  /** Bow up (rad): the trim with speed and the water's pitch. */
  get pitchRad(): number {
    return this.trimRad + this.buoyancy.pitchRad;
  }

  /** Starboard side down (rad): the bank into a turn and the water's roll. */
  get rollRad(): number {
    return this.bankRad + this.buoyancy.rollRad;
  }

  public(): BoatState {
    return {
      x: this.x, z: this.z, headingRad: this.headingRad, speedMps: this.speedMps, throttle: this.throttle, rudder: this.rudder,
      heaveM: this.heaveM, pitchRad: this.pitchRad, rollRad: this.rollRad,
    };
  }
}
