import { SimulationError } from '../errors.ts';
import { STEP_SECONDS } from '../loop.ts';
import { GRAVITY_MPS2 } from '../math/physics.ts';
import type { WavesMode } from '../types.ts';

/**
 * Physical parameters of the water. The spring stiffness of the report's columns is given as a
 * wave speed: k = 4c²/dx² turns the "pull toward the neighbours' mean" into the 2-D wave
 * equation h_tt = c²∇²h (docs/physics.md).
 */
export interface SimParams {
  /** Cells per side. */
  size: number;
  /** Cell spacing (m). */
  cellSizeM: number;
  /** Fixed time step (s). */
  dtS: number;
  /** Wave speed (m/s). Under cruising speed, so a moving boat leaves a Mach V of half-angle asin(c/U). */
  waveSpeedMps: number;
  /** Velocity damping rate γ (1/s): v ← v·(1 − γ·dt). */
  dampingPerS: number;
  /** Width of the absorbing border band (cells). */
  spongeCells: number;
  /** Damping rate at the very edge of the band (1/s); it ramps up quadratically across the band. */
  spongeRatePerS: number;
  /** Spray grows where |velocity| exceeds this (m/s)… */
  sprayThresholdMps: number;
  /** …at this rate per (m/s) of excess (1/s)… */
  sprayGrowthPerS: number;
  /** …decays at this rate (1/s)… */
  sprayDecayPerS: number;
  /** …and spreads to neighbours (fraction of the difference to their mean per step). */
  sprayDiffusion: number;
  /** Volume exchange kernel width (cells): displaced water goes to the cells around the hull. */
  displacementSigmaCells: number;
  /** Gravity (m/s²): deep water's dispersion ω² = g·k (the dispersive mode). */
  gravityMps2: number;
  /**
   * Extra amplitude damping (1/s) of the waves shorter than 4 cells, ramping in quadratically
   * to this at 2 cells (the dispersive mode): the grid resolves them too poorly to keep.
   */
  shortWaveDampingPerS: number;
  /** White water (the dispersive mode): foam grows where the slope passes this (dimensionless)… */
  foamSlope: number;
  /** …at this rate per unit of slope beyond it (1/s); */
  foamGrowthPerS: number;
  /** the stern's trail grows at this rate at full strength (1/s, from 7 m/s); */
  trailGrowthPerS: number;
  /** the bow's spray at planing speed, per m/s the hull's bottom moves down into the water. */
  bowSprayGrowth: number;
  /**
   * The dispersive mode's white water fades at this rate (1/s): foam lasts seconds, not the
   * springs' spray's one (docs/wake.md, "White water").
   */
  foamDecayPerS: number;
  /** The slick the foam leaves (the ripples damped): its fading rate (1/s)… */
  slickDecayPerS: number;
  /** …and how fully it takes up the foam (slick ≥ uptake × spray). */
  slickUptake: number;
}

/**
 * The velocity damping γ (1/s) for each wave mode. Deep water's waves of a metre and longer
 * lose their energy to viscosity over hours (2νk²: 2·10⁻⁵/s at 2 m, 10⁻⁶/s at 10 m), so a
 * wake's crests keep their height for as far as they run; 0.002/s (the far field's too) leaves
 * 98 % of the amplitude after 20 s, and the absorbing band takes what reaches the border. The
 * springs' membrane is no real water: it does not spread its waves out as they go, so its
 * echoes would ring on; 0.12/s settles it in seconds.
 */
export const DAMPING_PER_S: Readonly<Record<WavesMode, number>> = { dispersive: 0.002, springs: 0.12 };

export function defaultSimParams(size: number, waves: WavesMode = 'dispersive'): SimParams {
  return {
    size,
    cellSizeM: 0.5,
    dtS: STEP_SECONDS,
    waveSpeedMps: 3.6,
    dampingPerS: DAMPING_PER_S[waves],
    spongeCells: Math.max(4, Math.round(size / 16)),
    spongeRatePerS: 6,
    sprayThresholdMps: 0.9,
    sprayGrowthPerS: 4,
    sprayDecayPerS: 0.9,
    sprayDiffusion: 0.06,
    displacementSigmaCells: 1.2,
    gravityMps2: GRAVITY_MPS2,
    shortWaveDampingPerS: 3,
    foamSlope: 0.18,
    foamGrowthPerS: 25,
    trailGrowthPerS: 8,
    bowSprayGrowth: 1.5,
    foamDecayPerS: 0.3,
    slickDecayPerS: 1 / 90,
    slickUptake: 3,
  };
}

/** The 2-D five-point stencil with symplectic Euler is stable for c·dt/dx ≤ 1/√2 (CFL). */
export const CFL_LIMIT = Math.SQRT1_2;

/** Refuses parameters the scheme cannot integrate stably, with a sentence saying which and why. */
export function validateSimParams(p: SimParams): void {
  const positive: (keyof SimParams)[] = ['cellSizeM', 'dtS', 'waveSpeedMps'];
  for (const k of positive) {
    if (!(Number.isFinite(p[k]) && p[k] > 0)) throw new SimulationError(`Simulation parameter ${k} must be a positive number (got ${p[k]}).`);
  }
  for (const k of Object.keys(p) as (keyof SimParams)[]) {
    if (!Number.isFinite(p[k]) || p[k] < 0) throw new SimulationError(`Simulation parameter ${k} must be a finite number ≥ 0 (got ${p[k]}).`);
  }
  if (!Number.isInteger(p.size) || p.size < 16) throw new SimulationError(`Simulation size must be an integer of at least 16 cells (got ${p.size}).`);
  const courant = (p.waveSpeedMps * p.dtS) / p.cellSizeM;
  if (courant > CFL_LIMIT) {
    const maxC = (CFL_LIMIT * p.cellSizeM) / p.dtS;
    throw new SimulationError(
      `The water simulation would be unstable: wave speed ${p.waveSpeedMps} m/s with a ${(p.dtS * 1000).toFixed(2)} ms step ` +
        `and ${p.cellSizeM} m cells gives a Courant number c·dt/dx = ${courant.toFixed(3)}, above the limit 1/√2 ≈ 0.707. ` +
        `Use a wave speed up to ${maxC.toFixed(1)} m/s, larger cells or a shorter step.`,
    );
  }
  if ((p.dampingPerS + p.spongeRatePerS) * p.dtS >= 1) {
    throw new SimulationError(`Damping rates must stay below 1/dt = ${(1 / p.dtS).toFixed(0)} per second, or a step would reverse the velocity.`);
  }
  if (p.spongeCells * 2 >= p.size) throw new SimulationError(`The absorbing border (${p.spongeCells} cells) must be narrower than half the domain (${p.size} cells).`);
}
