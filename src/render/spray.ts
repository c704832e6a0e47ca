import type { GLContext } from '../gl/context.ts';
import type { PassState } from '../gl/state.ts';
import { Program } from '../gl/program.ts';
import { VertexArray } from '../gl/vertex-array.ts';
import { FOV_Y_RAD } from '../world/camera.ts';
import type { BoatPose } from '../world/world.ts';
import type { Scene } from '../world/scene.ts';
import { CHUNKS, SHADERS } from '../shaders.ts';

/** Droplets in front of the sea and sky they cover; the passes do not blend, so they are opaque. */
const SPRAY_PASS: PassState = { depth: 'less' };

/** Below this speed (m/s) the hull throws no spray; it is all there from PLANING_FULL_MPS. */
export const PLANING_START_MPS = 7;
export const PLANING_FULL_MPS = 11;

/**
 * Spray off the bow at planing speed, drawn as droplets: `count` points whose flights the vertex
 * shader computes from the sim's clock alone (shaders/spray.vert), so there is nothing to
 * update, nothing to upload, and the same step gives the same picture. Each droplet leaves the
 * bow wave's first crest (the stem to a third of the hull aft) where the bow was when it flew,
 * with half the boat's speed and a throw outward and up that grows with the boat's, and is gone
 * when it falls back below the still waterline. Its cost is `count` points a frame.
 */
export class SprayRenderer {
  private readonly ctx: GLContext;
  private readonly program: Program;
  private readonly vao: VertexArray;
  private readonly count: number;

  constructor(ctx: GLContext, scene: Scene, count: number) {
    this.ctx = ctx;
    this.count = count;
    this.program = new Program(ctx, { vert: SHADERS.sprayVert, frag: SHADERS.sprayFrag, chunks: CHUNKS });
    const sky = (i: number): number => 0.5 * (scene.zenith[i]! + scene.horizon[i]!);
    this.program.use().vec3('uSunColor', scene.sunColor[0]!, scene.sunColor[1]!, scene.sunColor[2]!).vec3('uSkyLight', sky(0), sky(1), sky(2));
    // No attributes: each droplet is gl_VertexID.
    this.vao = new VertexArray(ctx, []);
  }

  /** The planing share 0..1 at `speedMps`: what the droplets' throw is scaled by. */
  static strength(speedMps: number): number {
    const t = Math.min(Math.max((speedMps - PLANING_START_MPS) / (PLANING_FULL_MPS - PLANING_START_MPS), 0), 1);
    return t * t * (3 - 2 * t);
  }

  /**
   * Draws the droplets for the boat at `pose` moving at `speedMps`, its hull `halfLengthM` by
   * `halfBeamM`, seen from `eye` with `viewProjRel` (positions relative to the eye); `heightPx`
   * is the drawing buffer's height; `exposure` the camera's (src/render/exposure.ts).
   */
  draw(pose: BoatPose, speedMps: number, halfLengthM: number, halfBeamM: number, eye: ArrayLike<number>, viewProjRel: Float32Array, heightPx: number, timeS: number, exposure: number): void {
    const strength = SprayRenderer.strength(speedMps);
    if (strength <= 0 || this.count === 0) return;
    const { gl } = this.ctx;
    const fx = -Math.sin(pose.headingRad);
    const fz = -Math.cos(pose.headingRad);
    this.ctx.state.apply(SPRAY_PASS);
    this.program
      .use()
      .mat4('uViewProjRel', viewProjRel)
      .vec3('uStemRel', pose.x + fx * halfLengthM - eye[0]!, -eye[1]!, pose.z + fz * halfLengthM - eye[2]!)
      .vec2('uFwd', fx, fz)
      .float('uSpeed', speedMps)
      .float('uStrength', strength)
      .float('uTime', timeS)
      .vec2('uHull', halfLengthM, halfBeamM)
      .float('uPixelsPerM', heightPx / (2 * Math.tan(FOV_Y_RAD / 2)))
      .float('uExposure', exposure);
    this.vao.bind();
    gl.drawArrays(gl.POINTS, 0, this.count);
  }

  dispose(): void {
    this.program.dispose();
    this.vao.dispose();
  }
}
