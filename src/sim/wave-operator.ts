import type { Program } from '../gl/program.ts';
import springGlsl from '../../shaders/wave-spring.glsl?raw';
import type { SimParams } from './params.ts';

/**
 * The one seam for the wave physics. An operator is a GLSL chunk defining
 * `float waveVelocity(ivec2 src, vec4 c, vec4 xp, vec4 xn, vec4 zp, vec4 zn)` (the new vertical
 * velocity before damping), the uniforms it needs, and its own stability check. Forcing,
 * scrolling, the absorbing border, spray and rendering do not depend on which one runs.
 */
export interface WaveOperator {
  readonly name: string;
  readonly chunk: string;
  /** Throws SimulationError when the parameters are outside what the operator integrates stably. */
  validate(p: SimParams): void;
  setUniforms(program: Program, p: SimParams): void;
}

/** The report's spring columns: the five-point wave equation (CFL checked in validateSimParams). */
export const SPRING_OPERATOR: WaveOperator = {
  name: 'spring',
  chunk: springGlsl,
  validate: () => undefined,
  setUniforms(program, p) {
    program.float('uWaveK', (p.waveSpeedMps * p.waveSpeedMps * p.dtS) / (p.cellSizeM * p.cellSizeM));
  },
};
