import type { InputState } from '../input/input-state.ts';
import { wrapAngle } from '../math/scalar.ts';
import { Boat } from './boat.ts';
import { PROBE_POINTS } from './buoyancy.ts';
import { Camera } from './camera.ts';
import { applyInput, createDriveState } from './drive.ts';

/** The chase camera trails the boat's heading at this rate (1/s), so turns sweep, not snap. */
const FOLLOW_RATE_PER_S = 3;
/**
 * The cameras' share of the boat's motion on the water: the chase camera follows the heave
 * eased at CAMERA_EASE_PER_S; the first-person view turns with this share of the pitch and roll,
 * eased too, so the horizon moves as it does for a seated helmsman, not as the hull snaps.
 */
const CAMERA_EASE_PER_S = 4;
const SEAT_ROTATION_SHARE = 0.6;

/** The water the boat rides (src/hull-water.ts on the page; none: calm). */
export interface WaterSampler {
  /** Heights (m) of the water at n world points (xs[i], zs[i]), into out. */
  heights(xs: Float64Array, zs: Float64Array, n: number, out: Float64Array): void;
}

/** What the renderer needs of the boat's pose for one frame (interpolated between steps). */
export interface BoatPose {
  x: number;
  z: number;
  headingRad: number;
  /** Starboard side down, bow up (rad), rise (m): the whole attitude the hull is drawn with. */
  rollRad: number;
  trimRad: number;
  heaveM: number;
  rudder: number;
  propellerRad: number;
  /** Speed through the water (m/s), for the spray. */
  speedMps: number;
  /** What the cameras ride: eased heave (m), and the first person's share of pitch and roll (rad). */
  cameraHeaveM: number;
  cameraPitchRad: number;
  cameraRollRad: number;
}

export function createBoatPose(): BoatPose {
  return { x: 0, z: 0, headingRad: 0, rollRad: 0, trimRad: 0, heaveM: 0, rudder: 0, propellerRad: 0, speedMps: 0, cameraHeaveM: 0, cameraPitchRad: 0, cameraRollRad: 0 };
}

/**
 * The world: the boat, the camera and how the controls drive them, advanced in fixed steps.
 * It keeps the pose before the last step, so a frame between two steps can be drawn where the
 * boat was at that instant (`pose(alpha)`), and the eased heading the chase camera follows.
 * No GL, no DOM.
 */
export class World {
  readonly boat = new Boat();
  readonly camera = new Camera();
  readonly drive = createDriveState();
  /** The boat's place and heading before the last step. */
  readonly prev = { x: 0, z: 0, headingRad: 0 };
  private follow = 0;
  private prevFollow = 0;
  private readonly heights = new Float64Array(PROBE_POINTS);
  private camHeave = 0;
  private camPitch = 0;
  private camRoll = 0;

  /**
   * A fixed step's first half: the controls and the boat's motion over the water (its place and
   * heading, all the wake's forcing needs).
   */
  move(input: InputState, dt: number): void {
    const boat = this.boat;
    applyInput(input, boat, this.camera, this.drive, dt);
    this.prev.x = boat.x;
    this.prev.z = boat.z;
    this.prev.headingRad = boat.headingRad;
    boat.step(dt);
  }

  /**
   * A fixed step's second half, after `move`: the boat's heave, pitch and roll on the water `water`
   * gives under its hull (none: calm), then the cameras' easing. Nothing here moves the boat
   * over the water, so the wake can be stepped between the two halves.
   */
  ride(dt: number, water?: WaterSampler): void {
    const boat = this.boat;
    boat.placeProbes();
    const n = boat.probeX.length;
    if (water) water.heights(boat.probeX, boat.probeZ, n, this.heights);
    else this.heights.fill(0);
    boat.ride(this.heights, dt);
    const ease = 1 - Math.exp(-CAMERA_EASE_PER_S * dt);
    this.camHeave += (boat.heaveM - this.camHeave) * ease;
    this.camPitch += (boat.buoyancy.pitchRad * SEAT_ROTATION_SHARE - this.camPitch) * ease;
    this.camRoll += (boat.buoyancy.rollRad * SEAT_ROTATION_SHARE - this.camRoll) * ease;
    this.prevFollow = this.follow;
    this.follow = wrapAngle(this.follow + wrapAngle(boat.headingRad - this.follow) * (1 - Math.exp(-FOLLOW_RATE_PER_S * dt)));
  }

  /**
   * The boat's pose `alpha` (0..1) of the way from the step before the last to the last, into
   * `out`. @returns the heading the chase camera trails at that instant.
   */
  pose(alpha: number, out: BoatPose): number {
    const b = this.boat;
    const p = this.prev;
    out.x = p.x + (b.x - p.x) * alpha;
    out.z = p.z + (b.z - p.z) * alpha;
    out.headingRad = p.headingRad + wrapAngle(b.headingRad - p.headingRad) * alpha;
    out.rollRad = b.rollRad;
    out.trimRad = b.pitchRad;
    out.heaveM = b.heaveM;
    out.cameraHeaveM = this.camHeave;
    out.cameraPitchRad = this.camPitch;
    out.cameraRollRad = this.camRoll;
    out.rudder = b.rudder;
    out.propellerRad = b.propellerRad;
    out.speedMps = b.speedMps;
    return this.prevFollow + wrapAngle(this.follow - this.prevFollow) * alpha;
  }

  /** Sets boat fields (all or none). A teleport is not motion: nothing is interpolated across it. */
  setBoat(state: unknown): void {
    this.boat.set(state);
    if ((state as { rudder?: unknown }).rudder !== undefined) this.drive.rudderHeld = false;
    this.settle();
  }

  /** Sets camera fields (all or none). A camera placed by code stays put: no easing back. */
  setCamera(state: unknown): void {
    this.camera.set(state);
    this.drive.easeBack = false;
    this.follow = this.prevFollow = this.boat.headingRad;
  }

  private settle(): void {
    this.prev.x = this.boat.x;
    this.prev.z = this.boat.z;
    this.prev.headingRad = this.boat.headingRad;
    this.follow = this.prevFollow = this.boat.headingRad;
  }
}
