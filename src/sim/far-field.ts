import type { GLContext } from '../gl/context.ts';
import type { FullscreenTriangle } from '../gl/fullscreen.ts';
import { Framebuffer } from '../gl/framebuffer.ts';
import { Program } from '../gl/program.ts';
import type { PassState } from '../gl/state.ts';
import { Texture2D } from '../gl/texture.ts';
import { CHUNKS, SHADERS } from '../shaders.ts';
import { Domain } from './domain.ts';
import type { SimParams } from './params.ts';
import { SpectralStepper } from './spectral.ts';
import type { StepFrame, StepTarget } from './stepper.ts';

type Target = StepTarget & { dispose(): void };
import { squareSurface, type FarSurface } from './surface.ts';
import { FAR_BEHIND, FAR_EVERY } from './far-grid.ts';

/**
 * The wake beyond the fine simulation: a second dispersive simulation, coarser (2 m cells at
 * 'low'), that follows the boat, centred behind it along its track, and carries the fine one's waves on after
 * they leave it (docs/wake.md, "The far wake"). It has no hull of its own: every
 * FAR_EVERY fine steps each far cell inside the fine domain, away from its band, takes the fine
 * water's mean over the cell (shaders/far-couple.frag), and the far field then steps FAR_EVERY
 * fine steps at once. The sea draws it where the fine one fades out (shaders/sea.vert), from a
 * surface that lies between its last two states at the fine simulation's time
 * (shaders/far-surface.frag), so its waves move every frame, not every fourth.
 */
export class FarField {
  readonly params: SimParams;
  readonly ratio: number;
  readonly domain: Domain;
  readonly view: FarSurface;
  private readonly ctx: GLContext;
  private readonly tri: FullscreenTriangle;
  private readonly stepper: SpectralStepper;
  /** The last far state, the one before it (coupled: what the step started from), and a spare. */
  private cur: Target;
  private prev: Target;
  private spare: Target;
  private readonly couple: Program;
  private readonly surfaceProgram: Program;
  private readonly surface: Texture2D;
  private readonly surfaceFb: Framebuffer;
  private readonly surfacePass: PassState;
  private readonly frame: StepFrame = { shiftX: 0, shiftZ: 0, now: [0, 0, 1, 0], prev: [0, 0, 1, 0], hull: { halfLengthM: 1, halfBeamM: 1, draftM: 0 }, box: null, volume: 0 };
  /** Fine steps since the last far step (0…FAR_EVERY − 1), and the last far step's shift. */
  private since = 0;
  private shiftX = 0;
  private shiftZ = 0;
  private dirty = true;
  private readonly targets: Target[];

  constructor(ctx: GLContext, fine: SimParams, far: { params: SimParams; ratio: number }, tri: FullscreenTriangle, bounds: Readonly<Record<string, string>>, share: SpectralStepper, target: (label: string) => Target) {
    this.ctx = ctx;
    this.tri = tri;
    this.params = far.params;
    this.ratio = far.ratio;
    const { gl } = ctx;
    this.domain = new Domain(far.params.size, far.params.cellSizeM, FAR_BEHIND);
    this.targets = [target('far water A'), target('far water B'), target('far water C')];
    [this.cur, this.prev, this.spare] = this.targets as [Target, Target, Target];
    this.stepper = new SpectralStepper(ctx, far.params, tri, bounds, 3, share);
    this.couple = new Program(ctx, { vert: SHADERS.fullscreenVert, frag: SHADERS.farCoupleFrag, chunks: CHUNKS });
    // The fine cells not taken at the fine border: its band, where the sponge calms the water,
    // and two more.
    this.couple.use().int('uRatio', far.ratio).float('uFineBand', fine.spongeCells + 2);
    this.surfaceProgram = new Program(ctx, { vert: SHADERS.fullscreenVert, frag: SHADERS.farSurfaceFrag, chunks: CHUNKS });
    this.surfaceProgram.use().float('uCellSize', far.params.cellSizeM);
    this.surface = new Texture2D(ctx, {
      width: far.params.size,
      height: far.params.size,
      internalFormat: gl.RGBA16F,
      format: gl.RGBA,
      type: gl.HALF_FLOAT,
      filter: gl.LINEAR,
    });
    this.surfaceFb = new Framebuffer(ctx, 'far surface', [this.surface]);
    this.surfacePass = { target: this.surfaceFb, depth: false };
    this.view = squareSurface(this.surface, this.domain, far.params);
  }

  /** Calm water everywhere, the domain where it is. */
  clear(): void {
    for (const t of this.targets) this.ctx.state.clear(t.fb, 0, 0, 0, 0, false);
    this.since = 0;
    this.shiftX = this.shiftZ = 0;
    this.dirty = true;
  }

  /** Places the far domain behind a boat at (x, z) heading `headingRad`, and calms it. */
  reset(x: number, z: number, headingRad: number): void {
    this.domain.reset(x, z, headingRad);
    this.clear();
  }

  /**
   * After each fine step (the boat at x, z; the fine state and its domain as they now are):
   * every FAR_EVERY-th, the far field takes the fine water and steps on.
   */
  afterFineStep(x: number, z: number, headingRad: number, fineState: WebGLTexture | null, fine: Domain): void {
    this.dirty = true;
    if (++this.since < FAR_EVERY) return;
    this.since = 0;
    const { gl } = this.ctx;
    const d = this.domain;
    // 1. The fine water into the far field (in the far domain as it stands), into the spare.
    this.couple
      .use()
      .ivec2('uFineOffset', d.originCellX * this.ratio - fine.originCellX, d.originCellZ * this.ratio - fine.originCellZ)
      .texture('uFar', gl.TEXTURE_2D, this.cur.texture.handle)
      .texture('uFine', gl.TEXTURE_2D, fineState);
    this.ctx.state.apply(this.spare.pass);
    this.tri.draw();
    // 2. The step from there, the domain re-placed behind the boat, into the oldest state.
    d.update(x, z, headingRad);
    const f = this.frame;
    f.shiftX = this.shiftX = d.shiftX;
    f.shiftZ = this.shiftZ = d.shiftZ;
    const coupled = this.spare;
    this.stepper.step(coupled, this.prev, f);
    // The new state, the coupled one it stepped from, and the one before as the spare.
    const stepped = this.prev;
    this.spare = this.cur;
    this.prev = coupled;
    this.cur = stepped;
  }

  /** Writes the drawn surface at the fine simulation's time, once a frame at most. */
  updateSurface(): void {
    if (!this.dirty) return;
    const { gl } = this.ctx;
    this.surfaceProgram
      .use()
      .texture('uPrev', gl.TEXTURE_2D, this.prev.texture.handle)
      .texture('uCur', gl.TEXTURE_2D, this.cur.texture.handle)
      .ivec2('uShift', this.shiftX, this.shiftZ)
      .float('uFrac', this.since / FAR_EVERY);
    this.ctx.state.apply(this.surfacePass);
    this.tri.draw();
    this.dirty = false;
  }

  dispose(): void {
    this.stepper.dispose();
    for (const t of this.targets) t.dispose();
    this.couple.dispose();
    this.surfaceProgram.dispose();
    this.surfaceFb.dispose();
    this.surface.dispose();
  }
}
