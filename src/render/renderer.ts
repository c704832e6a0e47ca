import type { GLContext } from '../gl/context.ts';
import type { GpuTimer } from '../gl/gpu-timer.ts';
import type { ResolvedOptions } from '../options.ts';
import { createView, updateView, type CameraState, type View } from '../world/camera.ts';
import type { Scene } from '../world/scene.ts';
import type { FullscreenTriangle } from '../gl/fullscreen.ts';
import { Program } from '../gl/program.ts';
import type { WaterSim } from '../sim/water-sim.ts';
import { SeaRenderer } from './sea.ts';
import { SkyRenderer } from './sky.ts';
import { CHUNKS, SHADERS } from './shaders.ts';

/**
 * The frame's order. The sky is drawn last, on the far plane with the depth test, so each pixel
 * is shaded once (PERFORMANCE.md: a full-screen pass costs ~14 ms in software rendering); this
 * departs from DESIGN.md's "sky first" on purpose (docs/architecture.md).
 */
export class Renderer {
  readonly view: View = createView();
  private readonly ctx: GLContext;
  private readonly timer: GpuTimer;
  private readonly sky: SkyRenderer;
  readonly sea: SeaRenderer;
  private readonly sim: WaterSim;
  private readonly tri: FullscreenTriangle;
  private readonly debugProgram: Program | null;

  constructor(ctx: GLContext, scene: Scene, options: ResolvedOptions, timer: GpuTimer, sim: WaterSim, tri: FullscreenTriangle) {
    this.ctx = ctx;
    this.timer = timer;
    this.sim = sim;
    this.tri = tri;
    this.sky = new SkyRenderer(ctx, scene, options.quality === 'low' ? 256 : 512);
    this.sea = new SeaRenderer(ctx, scene, options.quality, options.seed);
    this.debugProgram = options.debug === 'sim' ? new Program(ctx, { vert: SHADERS.fullscreenVert, frag: SHADERS.simDebugFrag, chunks: CHUNKS }) : null;
  }

  /** ?debug=sim: the height and spray textures over the whole canvas. */
  private drawSimDebug(width: number, height: number): void {
    const { gl } = this.ctx;
    const p = this.debugProgram!;
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    gl.viewport(0, 0, width, height);
    gl.disable(gl.DEPTH_TEST);
    p.use()
      .float('uRange', 0.15)
      .float('uSpongeFraction', this.sim.params.spongeCells / this.sim.params.size)
      .texture('uSurface', gl.TEXTURE_2D, this.sim.surface.handle);
    this.tri.draw();
  }

  render(width: number, height: number, camera: CameraState, boatX: number, boatZ: number, headingRad: number, timeS: number): void {
    const { gl } = this.ctx;
    this.sim.updateSurface();
    if (this.debugProgram) {
      this.drawSimDebug(width, height);
      return;
    }
    updateView(this.view, camera, boatX, boatZ, headingRad, width / height);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    gl.viewport(0, 0, width, height);
    gl.enable(gl.DEPTH_TEST);
    gl.depthFunc(gl.LESS);
    gl.depthMask(true);
    gl.clearColor(0, 0, 0, 1);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);

    this.timer.begin('sea');
    this.sea.draw(this.view, this.sim, this.sky.cube.handle, timeS);
    this.timer.end();

    this.timer.begin('sky');
    this.sky.draw(this.view.viewRotProj);
    this.timer.end();
  }

  dispose(): void {
    this.sky.dispose();
    this.sea.dispose();
    this.debugProgram?.dispose();
  }
}
