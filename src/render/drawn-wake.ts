import type { GLContext } from '../gl/context.ts';
import { Framebuffer } from '../gl/framebuffer.ts';
import type { FullscreenTriangle } from '../gl/fullscreen.ts';
import { Program } from '../gl/program.ts';
import type { PassState } from '../gl/state.ts';
import { Texture2D } from '../gl/texture.ts';
import { CHUNKS, SHADERS } from '../shaders.ts';

import type { QualityProfile } from '../options.ts';
import type { DrawnWakeView } from '../sim/surface.ts';
import { seaGridConfig } from './sea-grid.ts';

/**
 * Under a wind sea, the mip level of the sim's surface texture the wake is drawn at: half a
 * level past the one whose cell is the grid's finest spacing, so the wake's geometry holds the
 * waves the grid can draw and `seaHeightAt` (which samples the same textures) is what is drawn;
 * the fragments shade with every cell.
 */
export function drawnWakeLod(profile: QualityProfile, simCellM: number): number {
  const cfg = seaGridConfig(profile.seaPatchWind);
  return Math.max(0, Math.log2(cfg.leafSizeM / cfg.patch / simCellM) + 0.5);
}

/**
 * The wake smoothed to what the sea's grid carries under a wind sea: the surface texture's
 * height at fractional mip level `lod`, as a trilinear tap of a box-filtered mip chain gives it,
 * from two small textures (levels floor(lod) and floor(lod) + 1) that two passes make once a
 * frame (the renderer's work, after the sim's surface pass: src/gpu.ts). generateMipmap on the 256² half-float surface cost 4–6 ms a frame here, the two passes
 * next to nothing (docs/performance.md, "The drawn wake, and the wind sea's CPU work beside
 * the sim"). A vertex, or the probe that `heightsDrawn` uses, blends the two taps by `blend`.
 */
export class DrawnWake implements DrawnWakeView {
  readonly blend: number;
  /** The fine texture's mip level of the surface. */
  readonly level: number;
  private readonly ctx: GLContext;
  private readonly tri: FullscreenTriangle;
  private readonly fineTex: Texture2D;
  private readonly coarseTex: Texture2D;
  private readonly finePass: PassState;
  private readonly coarsePass: PassState;
  private readonly fineFb: Framebuffer;
  private readonly coarseFb: Framebuffer;
  private readonly program: Program;

  /** For a surface of `size` cells a side, at mip level `lod` (≥ 0). */
  constructor(ctx: GLContext, tri: FullscreenTriangle, size: number, lod: number) {
    if (!(lod >= 0) || !Number.isFinite(lod)) throw new RangeError(`DrawnWake: the mip level must be a finite number ≥ 0, not ${lod}`);
    this.ctx = ctx;
    this.tri = tri;
    const { gl } = ctx;
    this.level = Math.floor(lod);
    this.blend = lod - this.level;
    const make = (n: number): Texture2D => new Texture2D(ctx, { width: n, height: n, internalFormat: gl.R16F, format: gl.RED, type: gl.HALF_FLOAT, filter: gl.LINEAR });
    this.fineTex = make(Math.max(1, size >> this.level));
    this.coarseTex = make(Math.max(1, size >> (this.level + 1)));
    this.fineFb = new Framebuffer(ctx, 'drawn wake', [this.fineTex]);
    this.coarseFb = new Framebuffer(ctx, 'drawn wake, coarse', [this.coarseTex]);
    this.finePass = { target: this.fineFb, depth: false };
    this.coarsePass = { target: this.coarseFb, depth: false };
    this.program = new Program(ctx, { vert: SHADERS.fullscreenVert, frag: SHADERS.simDrawnFrag, chunks: CHUNKS });
  }

  get fine(): WebGLTexture | null {
    return this.fineTex.handle;
  }

  get coarse(): WebGLTexture | null {
    return this.coarseTex.handle;
  }

  /** Makes both from the surface texture (R height, bilinear), after the surface pass. */
  update(surface: WebGLTexture | null): void {
    const { gl } = this.ctx;
    const p = this.program.use();
    p.texture('uSrc', gl.TEXTURE_2D, surface).int('uBlock', 1 << this.level);
    this.ctx.state.apply(this.finePass);
    this.tri.draw();
    p.texture('uSrc', gl.TEXTURE_2D, this.fineTex.handle).int('uBlock', 2);
    this.ctx.state.apply(this.coarsePass);
    this.tri.draw();
  }

  dispose(): void {
    this.program.dispose();
    this.fineFb.dispose();
    this.coarseFb.dispose();
    this.fineTex.dispose();
    this.coarseTex.dispose();
  }
}
