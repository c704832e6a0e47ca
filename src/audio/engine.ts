import { clamp } from '../math/scalar.ts';

/**
 * What the sound is made from, each frame: the outboard's revolutions and load, the boat's speed
 * through the water, and the slaps of the hull on the waves. Pure numbers, no Web Audio: the
 * real-time driver (src/audio/boat-sound.ts) and the offline test feed the same states to the
 * same graph (src/audio/synth.ts).
 *
 *     const engine = new EngineModel();
 *     const state = engine.step(boat.throttle, boat.speedMps, boat.heaveM, boat.pitchRad, dt);
 *     graph.apply(state, ctx.currentTime);
 */
export interface EngineState {
  /** Crankshaft revolutions per minute. */
  rpm: number;
  /** 0 … 1: how much more the throttle asks than the speed gives (a loaded, labouring motor). */
  load: number;
  /** The boat's speed through the water (m/s, either way). */
  speedMps: number;
  /** 0: none; else a slap of this strength (0 … 1) starts now. */
  slap: number;
}

/** A small two-stroke outboard: idle, and the revolutions at full throttle and full speed. */
export const IDLE_RPM = 900;
export const MAX_RPM = 5600;
/** Firings per revolution: a twin two-stroke fires each cylinder once a turn. */
export const FIRINGS_PER_REV = 2;
/** The boat's top speed at full throttle (src/world/boat.ts's tuning). */
const TOP_SPEED_MPS = 12.3;
/**
 * From rest at full throttle the propeller holds the revolutions down to this share of the
 * span; they rise the rest of the way as the hull picks up speed.
 */
const LOADED_SHARE = 0.72;
/** Astern the propeller works a smaller share of the motor's power. */
const ASTERN_SHARE = 0.6;
/** The flywheel and the throttle's linkage: the revolutions follow in about this long (s). */
const RPM_TIME_S = 0.35;
/** Where the bow is, ahead of the pitch axis (m): its vertical speed is what slaps. */
const BOW_ARM_M = 1.8;
/** A slap: the bow falling at least this fast (m/s) stopped within a frame or two. */
const SLAP_FALL_MPS = 0.35;
/** The stop: the bow's upward change of speed (m/s²) that says it met the water. */
const SLAP_DECEL_MPS2 = 2.5;
/** The bow's fall (m/s) that makes the loudest slap. */
const SLAP_FULL_MPS = 1.6;
/** Slaps no closer together than this (s): a hull meets one wave at a time. */
const SLAP_GAP_S = 0.22;

/** The revolutions and load a throttle and speed settle to. */
export function engineTarget(throttle: number, speedMps: number): { rpm: number; load: number } {
  const t = Math.abs(clamp(throttle, -1, 1)) * (throttle < 0 ? ASTERN_SHARE : 1);
  const speedShare = clamp(Math.abs(speedMps) / TOP_SPEED_MPS, 0, 1);
  const rpm = IDLE_RPM + (MAX_RPM - IDLE_RPM) * t * (LOADED_SHARE + (1 - LOADED_SHARE) * speedShare);
  return { rpm, load: clamp(t - speedShare, 0, 1) };
}

/** Firing frequency (Hz) at a number of revolutions: the motor's fundamental. */
export function firingHz(rpm: number): number {
  return (rpm / 60) * FIRINGS_PER_REV;
}

/** The engine's revolutions over time and the slap detector, stepped once a frame. */
export class EngineModel {
  private readonly state: EngineState = { rpm: IDLE_RPM, load: 0, speedMps: 0, slap: 0 };
  private lastHeave = Number.NaN;
  private lastPitch = 0;
  private lastBowV = 0;
  private fallMps = 0;
  private sinceSlapS = SLAP_GAP_S;

  /** Forgets the ride's history (a boat set somewhere else must not slap on arrival). */
  reset(): void {
    this.lastHeave = Number.NaN;
    this.fallMps = 0;
  }

  /**
   * One frame of dt seconds; the returned object is reused. The slap comes from the ride: the
   * bow's vertical speed (heave rate plus the pitch rate times the bow's arm) falling fast,
   * then stopped sharply, is the hull landing on a wave.
   */
  step(throttle: number, speedMps: number, heaveM: number, pitchRad: number, dt: number): EngineState {
    const s = this.state;
    const target = engineTarget(throttle, speedMps);
    const k = dt > 0 ? 1 - Math.exp(-dt / RPM_TIME_S) : 0;
    s.rpm += (target.rpm - s.rpm) * k;
    s.load += (target.load - s.load) * k;
    s.speedMps = Math.abs(speedMps);
    s.slap = 0;
    this.sinceSlapS += dt;
    if (dt > 0 && Number.isFinite(this.lastHeave)) {
      const bowV = (heaveM - this.lastHeave) / dt + (BOW_ARM_M * (pitchRad - this.lastPitch)) / dt;
      if (bowV < 0) this.fallMps = Math.max(this.fallMps, -bowV);
      const stop = (bowV - this.lastBowV) / dt;
      if (this.fallMps >= SLAP_FALL_MPS && stop >= SLAP_DECEL_MPS2 && bowV > -0.5 * this.fallMps && this.sinceSlapS >= SLAP_GAP_S) {
        s.slap = clamp(this.fallMps / SLAP_FULL_MPS, 0.15, 1);
        this.sinceSlapS = 0;
      }
      if (bowV >= 0 || s.slap > 0) this.fallMps = 0;
      this.lastBowV = bowV;
    }
    this.lastHeave = heaveM;
    this.lastPitch = pitchRad;
    return s;
  }
}
