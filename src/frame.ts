import type { GpuBundle } from './gpu.ts';
import type { InputState } from './input/input-state.ts';
import { FpsMeter, STEP_SECONDS, type Loop } from './loop.ts';
import type { WindSea } from './sea/wind-sea.ts';
import type { Stats } from './types.ts';
import type { DomBindings } from './ui/bindings.ts';
import { createBoatPose, type World } from './world/world.ts';

/**
 * The frame script: what one frame does, every pass in order, in one function (`run`). The
 * manual clock's `step(n)` and the real-time loop both come here; each pass lives in its room.
 */
export class FrameScript {
  /** Fixed steps run since the start. */
  simSteps = 0;
  /**
   * The sea's clock in fixed steps: the simulated time is clockSteps × STEP_SECONDS. It moves
   * with simSteps; `Wakefield.setTime` puts it elsewhere (a rebuilt instance carries it on, so
   * the wind sea does not jump).
   */
  clockSteps = 0;
  /** Frames drawn, and the real-time loop's frames a second (0 with the manual clock). */
  frames = 0;
  fps = 0;
  private readonly world: World;
  private readonly gpu: GpuBundle;
  private readonly windSea: WindSea;
  private readonly dom: DomBindings;
  private readonly loop: Loop;
  private readonly pose = createBoatPose();
  private readonly fpsMeter = new FpsMeter();
  /** What the HUD is told of the loop's policy (src/governor.ts), reused each frame. */
  private readonly slowState = { timeScale: 1, slowed: false };
  private readonly statsState: Stats = { frames: 0, simSteps: 0, fps: 0, stepsLastFrame: 0, slowed: false, timeScale: 1, renderScale: 1, gpuMs: null, gpuPassMs: {}, seaTriangles: 0, exposure: 0, liveObjects: 0, width: 0, height: 0 };

  constructor(world: World, gpu: GpuBundle, dom: DomBindings, loop: Loop) {
    this.world = world;
    this.gpu = gpu;
    this.windSea = gpu.windSea;
    this.dom = dom;
    this.loop = loop;
  }

  /**
   * `steps` fixed steps of the world and the water, then, with `draw` and a context, the
   * picture `alpha` of the way between the last two steps. `manual` (the manual clock): take the wake under the
   * hull whether or not its fence has passed, so the same calls give the same numbers.
   */
  run(input: InputState, steps: number, alpha: number, manual: boolean, draw: boolean): void {
    const { world, gpu, windSea } = this;
    const { boat } = world;
    const water = gpu.water;
    const probes = boat.probeX.length;
    this.dom.poll(); // a gamepad into the input state
    if (steps > 0) water.take(probes, manual); // the wake under the hull, sampled after the last batch
    for (let i = 0; i < steps; i++) {
      water.timeS = (this.clockSteps + 1) * STEP_SECONDS;
      world.move(input, STEP_SECONDS); // controls, the boat over the water
      // Step: the wake under the hull's move. Sent before the ride, so the GPU runs it while the
      // CPU makes the wind sea under the hull (the same numbers as in the other order).
      if (!gpu.lost) gpu.step(boat.x, boat.z, boat.headingRad, world.prev);
      world.ride(STEP_SECONDS, water); // heave, pitch and roll on the water under the hull
      this.simSteps++;
      this.clockSteps++;
    }
    if (steps > 0) {
      boat.placeProbes();
      water.start(boat.probeX, boat.probeZ, probes); // the wake under the hull, for the next batch
      gpu.afterSteps(this.simSteps); // copy: the context-loss copy of the water, when one is due
    }
    if (!draw || gpu.lost) return;
    const timeS = this.clockSteps * STEP_SECONDS;
    const follow = world.pose(alpha, this.pose);
    windSea.update(timeS, true); // wind-sea update: the whole sea's CPU fields for the picture
    gpu.beginFrame(); // the drawing buffer's size, the GPU timers
    gpu.surface(); // surface: the sim's state into the half-float texture the sea samples
    gpu.draw(world.camera, this.pose, follow, timeS); // boat, clip plane, sea (its textures uploaded first), sky
    this.hud(manual); // the HUD's text, at most every 200 ms
  }

  /** The figures `Wakefield.stats` gives: this script's counts, the loop's policy, the GPU's side. */
  stats(): Stats {
    const { loop } = this;
    const s = this.gpu.fillStats(this.statsState);
    s.simSteps = this.simSteps;
    s.frames = this.frames;
    s.fps = this.fps;
    s.stepsLastFrame = loop.clock.lastSteps;
    s.timeScale = loop.running ? loop.governor.timeScale : 1;
    s.slowed = loop.clock.slowed || s.timeScale < 1;
    return { ...s, gpuPassMs: { ...s.gpuPassMs } };
  }

  private hud(manual: boolean): void {
    const { world, loop, slowState } = this;
    slowState.timeScale = loop.running ? loop.governor.timeScale : 1;
    slowState.slowed = loop.running && (loop.clock.slowed || slowState.timeScale < 1);
    this.dom.frame(world.boat, world.camera.mode, this.fps, world.drive.helpToggles, manual, slowState);
    world.drive.helpToggles = 0;
    this.frames++;
    if (!manual) this.fps = this.fpsMeter.frame(performance.now());
  }
}
