import type { GLContext } from '../gl/context.ts';
import type { GpuTimer } from '../gl/gpu-timer.ts';
import type { ResolvedOptions } from '../options.ts';
import { createView, updateView, type CameraRide, type View } from '../world/camera.ts';
import type { WindSea } from '../sea/wind-sea.ts';
import type { CameraState } from '../types.ts';
import type { FullscreenTriangle } from '../gl/fullscreen.ts';
import { Program } from '../gl/program.ts';
import type { PassState } from '../gl/state.ts';
import type { DrawnWakeView, WaterSurface } from '../sim/surface.ts';
import * as mat4 from '../math/mat4.ts';
import type { ObjMesh } from '../model/obj.ts';
import { BoatRenderer } from './boat.ts';
import type { BoatPose } from '../world/world.ts';
import { exposureFor, meterLuminance, type MeterWater } from './exposure.ts';
import { SeaRenderer } from './sea.ts';
import { HAZE_M, WATER_COLOR, type Scene } from '../world/scene.ts';
import { SkyRenderer } from './sky.ts';
import { SprayRenderer } from './spray.ts';
import { PART } from '../model/parts.ts';
import { CHUNKS, SHADERS } from '../shaders.ts';

/** ?debug=sim: the textures over the canvas. */
const DEBUG_PASS: PassState = { depth: false };

/**
 * The picture's passes in order: boat, its clip plane, sea, sky, then the spray's droplets. The
 * sky is drawn on the far plane with the depth test, so each pixel is shaded once
 * (docs/performance.md: a full-screen pass costs ~14 ms in software rendering;
 * docs/architecture.md, "Choices, and why"); the droplets are points in front of it.
 */
export class Renderer {
  readonly view: View = createView();
  private readonly ctx: GLContext;
  private readonly timer: GpuTimer;
  private readonly sky: SkyRenderer;
  readonly sea: SeaRenderer;
  boat: BoatRenderer | null = null;
  private readonly spray: SprayRenderer;
  /** The hull's half length and half beam (m), for the spray; from the boat's mesh. */
  private hullHalf: [number, number] = [2, 0.8];
  private readonly scene: Scene;
  private readonly seed: number;
  private readonly viewEye = mat4.create();
  private readonly viewProjEye = mat4.create();
  private readonly zero = new Float32Array(3);
  private readonly up = new Float32Array([0, 1, 0]);
  /** The sim's surface texture; replaced when 'auto' halves the sim (GpuBundle.resizeSim). */
  surface: WaterSurface;
  /** Under a wind sea the wake as the sea's vertices draw it (src/render/drawn-wake.ts), else null. */
  drawn: DrawnWakeView | null = null;
  private readonly tri: FullscreenTriangle;
  private readonly debugProgram: Program | null;
  private readonly windSea: WindSea;
  /** debug=surface-xz / surface-y: the sea alone, drawn as its positions (1, 2), else 0. */
  private readonly debugSurface: number;
  private readonly ride: CameraRide = { heaveM: 0, pitchRad: 0, rollRad: 0 };
  /** The camera's exposure this frame, metered for the scene in view (exposure.ts). */
  exposure = 0;
  private readonly meterWater: MeterWater;
  /** The wind sea's height under the chase camera, which keeps above it. */
  private readonly floorAt = (x: number, z: number): number => this.windSea.heightAt(x, z);

  constructor(ctx: GLContext, scene: Scene, options: ResolvedOptions, timer: GpuTimer, surface: WaterSurface, tri: FullscreenTriangle, windSea: WindSea) {
    this.ctx = ctx;
    this.scene = scene;
    this.seed = options.seed;
    this.timer = timer;
    this.surface = surface;
    this.tri = tri;
    this.sky = new SkyRenderer(ctx, scene, options.profile.skyFaceSize);
    this.meterWater = { color: WATER_COLOR, sunColor: scene.sunColor, hazeM: HAZE_M };
    this.windSea = windSea;
    this.debugSurface = options.debug === 'surface-xz' ? 1 : options.debug === 'surface-y' ? 2 : 0;
    this.sea = new SeaRenderer(ctx, scene, options.profile, options.seed, windSea, this.debugSurface);
    this.spray = new SprayRenderer(ctx, scene, options.profile.sprayDroplets);
    this.debugProgram = options.debug === 'sim' ? new Program(ctx, { vert: SHADERS.fullscreenVert, frag: SHADERS.simDebugFrag, chunks: CHUNKS }) : null;
  }

  /** Builds the boat's GPU side from its mesh (replacing any earlier one). */
  setBoatMesh(mesh: ObjMesh): BoatRenderer {
    this.boat?.dispose();
    this.boat = new BoatRenderer(this.ctx, this.scene, mesh, this.seed);
    const hull = this.boat.parts.bounds(PART.outerHull) ?? mesh.bounds;
    this.hullHalf = [(hull.max[2] - hull.min[2]) / 2, (hull.max[0] - hull.min[0]) / 2];
    return this.boat;
  }

  /** ?debug=sim: the height and spray textures over the whole canvas. */
  private drawSimDebug(): void {
    const { gl } = this.ctx;
    const p = this.debugProgram!;
    this.ctx.state.apply(DEBUG_PASS);
    p.use()
      .float('uRange', 0.15)
      .float('uSpongeFraction', this.surface.edgeCells / this.surface.size)
      .texture('uSurface', gl.TEXTURE_2D, this.surface.texture);
    this.tri.draw();
  }

  /** `followRad`: the heading the chase camera trails (first person rides the boat's own). */
  render(width: number, height: number, camera: CameraState, pose: BoatPose, followRad: number, timeS: number): void {
    const state = this.ctx.state;
    state.canvasWidth = width;
    state.canvasHeight = height;
    if (this.debugProgram) {
      this.drawSimDebug();
      return;
    }
    const first = camera.mode === 'first';
    // First person sits in the hull (its heave) and turns with its share of pitch and roll;
    // the chase camera rides the eased heave.
    this.ride.heaveM = first ? pose.heaveM : pose.cameraHeaveM;
    this.ride.pitchRad = first ? pose.cameraPitchRad : 0;
    this.ride.rollRad = first ? pose.cameraRollRad : 0;
    updateView(this.view, camera, pose.x, pose.z, first ? pose.headingRad : followRad, width / height, this.ride, this.windSea.active ? this.floorAt : undefined);
    // The same view with the eye at the origin, for geometry given relative to the eye.
    mat4.lookAt(this.viewEye, this.zero, this.view.dir, this.up);
    mat4.multiply(this.viewProjEye, this.view.proj, this.viewEye);
    this.exposure = exposureFor(meterLuminance(this.view, this.sky.meter, this.meterWater));
    state.clear(null, 0, 0, 0, 1, true);

    if (this.boat && !this.debugSurface) {
      this.timer.begin('boat');
      this.boat.draw(pose, this.view.eye, this.viewProjEye, this.sky.cube.handle, this.exposure);
      this.timer.end();
    }

    this.timer.begin('sea');
    this.sea.draw(this.view, this.surface, this.drawn, this.sky.dome.handle, timeS, this.exposure);
    this.timer.end();

    if (this.debugSurface) return;
    this.timer.begin('sky');
    this.sky.draw(this.view.viewRotProj, this.exposure);
    this.timer.end();

    this.timer.begin('spray');
    this.spray.draw(pose, pose.speedMps, this.hullHalf[0], this.hullHalf[1], this.view.eye, this.viewProjEye, height, timeS, this.exposure);
    this.timer.end();
  }

  dispose(): void {
    this.sky.dispose();
    this.sea.dispose();
    this.spray.dispose();
    this.boat?.dispose();
    this.debugProgram?.dispose();
  }
}
