import type { GLContext } from '../gl/context.ts';
import type { Framebuffer } from '../gl/framebuffer.ts';
import type { FullscreenTriangle } from '../gl/fullscreen.ts';
import { Program } from '../gl/program.ts';
import type { PassState } from '../gl/state.ts';
import type { Texture2D } from '../gl/texture.ts';
import { CHUNKS, SHADERS } from '../shaders.ts';
import type { HullShape } from './hull.ts';
import type { SimParams } from './params.ts';
import type { WaveOperator } from './wave-operator.ts';

/** One of the two state textures (R height, G velocity, B spray) and the passes that write it. */
export interface StepTarget {
  readonly texture: Texture2D;
  readonly fb: Framebuffer;
  /** The whole texture. */
  readonly pass: PassState;
  /** The square around the hull (the frame's box), for a forcing draw. */
  readonly forcingPass: PassState;
}

/** What one step needs to know, made by WaterSim (positions relative to texel (0,0)'s centre). */
export interface StepFrame {
  shiftX: number;
  shiftZ: number;
  /** Hull pose after and before the step: x, z (m), cos and sin of the heading. */
  readonly now: [number, number, number, number];
  readonly prev: [number, number, number, number];
  hull: HullShape;
  /** Cells the hull reaches from either pose, x0, z0, width, height; null when none are inside. */
  box: [number, number, number, number] | null;
  /** Σ height over the cells (m), the volume a step keeps where the operator can (dispersive). */
  volume: number;
}

/** Sets the hull's uniforms (shaders/hull.glsl's uHull and the two poses) on a bound program. */
export function hullUniforms(program: Program, f: StepFrame): Program {
  return program
    .vec4('uPoseNow', f.now[0], f.now[1], f.now[2], f.now[3])
    .vec4('uPosePrev', f.prev[0], f.prev[1], f.prev[2], f.prev[3])
    .vec3('uHull', f.hull.halfLengthM, f.hull.halfBeamM, f.hull.draftM);
}

/**
 * The seam for the wave physics (docs/architecture.md): a stepper takes the state in `read`
 * and writes the state one step later into `write`, in the same layout, so everything around it
 * (scrolling bookkeeping, copies, read-back, the surface pass, the renderer) is shared.
 */
export interface WaveStepper {
  step(read: StepTarget, write: StepTarget, frame: StepFrame): void;
  dispose(): void;
}

/**
 * A local operator (the springs): one pass per step, shaders/sim-step.frag with the operator's
 * GLSL chunk, in two draws: the whole domain, then the square around the hull with the forcing.
 */
export class LocalStepper implements WaveStepper {
  private readonly ctx: GLContext;
  private readonly tri: FullscreenTriangle;
  private readonly stepProgram: Program;
  private readonly forcingProgram: Program;

  constructor(ctx: GLContext, p: SimParams, tri: FullscreenTriangle, operator: WaveOperator, kernel: Float32Array, bounds: Readonly<Record<string, string>>) {
    this.ctx = ctx;
    this.tri = tri;
    const chunk = CHUNKS[operator.chunkFile];
    if (chunk === undefined) throw new Error(`The wave operator '${operator.name}' names ${operator.chunkFile}, which src/shaders.ts does not register.`);
    const chunks = { ...CHUNKS, 'wave-op.glsl': chunk };
    this.stepProgram = new Program(ctx, { vert: SHADERS.fullscreenVert, frag: SHADERS.simStepFrag, chunks, defines: { FORCING: 0, ...bounds } });
    this.forcingProgram = new Program(ctx, { vert: SHADERS.fullscreenVert, frag: SHADERS.simStepFrag, chunks, defines: { FORCING: 1, ...bounds } });
    for (const program of [this.stepProgram, this.forcingProgram]) {
      const prog = program.use();
      prog
        .float('uDt', p.dtS)
        .float('uCellSize', p.cellSizeM)
        .float('uDamping', p.dampingPerS)
        .float('uSpongeCells', p.spongeCells)
        .float('uSpongeRate', p.spongeRatePerS)
        .vec4('uSpray', p.sprayThresholdMps, p.sprayGrowthPerS, p.sprayDecayPerS, p.sprayDiffusion)
        .floatv('uKernel', kernel);
      operator.setUniforms(prog, p);
    }
  }

  step(read: StepTarget, write: StepTarget, f: StepFrame): void {
    const { gl } = this.ctx;
    const tex = read.texture.handle;
    this.ctx.state.apply(write.pass);
    this.stepProgram.use().ivec2('uShift', f.shiftX, f.shiftZ).texture('uState', gl.TEXTURE_2D, tex);
    this.tri.draw();
    if (!f.box) return;
    hullUniforms(this.forcingProgram.use(), f).ivec2('uShift', f.shiftX, f.shiftZ).texture('uState', gl.TEXTURE_2D, tex);
    this.ctx.state.apply(write.forcingPass);
    this.tri.draw();
  }

  dispose(): void {
    this.stepProgram.dispose();
    this.forcingProgram.dispose();
  }
}
