import type { Program } from '../gl/program.ts';
import type { SimParams } from './params.ts';

/**
 * The one seam for the wave physics. An operator is a GLSL chunk in shaders/ defining
 * `float waveVelocity(ivec2 src, vec4 c, vec4 xp, vec4 xn, vec4 zp, vec4 zn)` (the new vertical
 * velocity before damping), registered by file name in src/shaders.ts, and this description of
 * it: the uniforms it needs, its own stability check and its CPU twin. Forcing, scrolling, the
 * absorbing border, spray and rendering do not depend on which one runs. No shader text is
 * imported here, so the CPU reference runs in Node too.
 */
export interface WaveOperator {
  readonly name: string;
  /** Its GLSL chunk's file name, a key of CHUNKS in src/shaders.ts. */
  readonly chunkFile: string;
  /** Throws SimulationError when the parameters are outside what the operator integrates stably. */
  validate(p: SimParams): void;
  setUniforms(program: Program, p: SimParams): void;
  /**
   * The same as the chunk's waveVelocity, on the CPU, for the reference (src/sim/reference.ts):
   * the new vertical velocity of cell (i, j) of the old state before damping, given its old
   * velocity and the old heights (`height(i, j)` is 0 outside the domain).
   */
  cpuVelocity(height: (i: number, j: number) => number, i: number, j: number, velocity: number, p: SimParams): number;
}

/** The report's spring columns: the five-point wave equation (CFL checked in validateSimParams). */
export const SPRING_OPERATOR: WaveOperator = {
  name: 'spring',
  chunkFile: 'wave-spring.glsl',
  validate: () => undefined,
  setUniforms(program, p) {
    program.float('uWaveK', springK(p));
  },
  cpuVelocity(height, i, j, velocity, p) {
    const laplacian = height(i + 1, j) + height(i - 1, j) + height(i, j + 1) + height(i, j - 1) - 4 * height(i, j);
    return velocity + springK(p) * laplacian;
  },
};

/** c²·dt/dx²: the velocity change per step per metre of Laplacian. */
function springK(p: SimParams): number {
  return (p.waveSpeedMps * p.waveSpeedMps * p.dtS) / (p.cellSizeM * p.cellSizeM);
}
