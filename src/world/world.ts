import type { InputState } from '../input/input-state.ts';
import { wrapAngle } from '../math/scalar.ts';
import { Boat } from './boat.ts';
import { Camera } from './camera.ts';
import { applyInput, createDriveState } from './drive.ts';

/** The chase camera trails the boat's heading at this rate (1/s), so turns sweep, not snap. */
const FOLLOW_RATE_PER_S = 3;

/** What the renderer needs of the boat's pose for one frame (interpolated between steps). */
export interface BoatPose {
  x: number;
  z: number;
  headingRad: number;
  rollRad: number;
  trimRad: number;
  rudder: number;
  propellerRad: number;
}

export function createBoatPose(): BoatPose {
  return { x: 0, z: 0, headingRad: 0, rollRad: 0, trimRad: 0, rudder: 0, propellerRad: 0 };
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

  /** One fixed step: the controls, then the boat's dynamics, then the chase camera's easing. */
  step(input: InputState, dt: number): void {
    const boat = this.boat;
    applyInput(input, boat, this.camera, this.drive, dt);
    this.prev.x = boat.x;
    this.prev.z = boat.z;
    this.prev.headingRad = boat.headingRad;
    boat.step(dt);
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
    out.trimRad = b.trimRad;
    out.rudder = b.rudder;
    out.propellerRad = b.propellerRad;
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
