import type { InputState } from '../input/input-state.ts';
import { clamp, wrapAngle } from '../math/scalar.ts';
import type { Boat } from './boat.ts';
import { CHASE_DISTANCE_M, PITCH_LIMIT_RAD, type Camera } from './camera.ts';

/** How fast controls move (per second), and how the camera answers the pointer. */
export const DRIVE = {
  throttleRate: 0.7,
  rudderRate: 3.5,
  rudderReturnRate: 4,
  lookRadPerPx: 0.005,
  /** The chase camera waits this long after a drag, then eases back behind the boat. */
  easeDelayS: 1.2,
  easeRate: 1.6,
  wheelZoomPerPx: 0.0015,
} as const;

/** Camera-side state the drive keeps between steps. */
export interface DriveState {
  sinceLookS: number;
  /** Set by a pointer orbit, cleared once back behind the boat (or by setCamera). */
  easeBack: boolean;
  /** The controls moved the rudder: it returns to centre when they let go. */
  rudderHeld: boolean;
  helpToggles: number;
}

export function createDriveState(): DriveState {
  return { sinceLookS: 0, easeBack: false, rudderHeld: false, helpToggles: 0 };
}

function toward(v: number, target: number, maxStep: number): number {
  return v < target ? Math.min(target, v + maxStep) : Math.max(target, v - maxStep);
}

/** One fixed step of the controls: input state → boat throttle/rudder and camera. */
export function applyInput(input: InputState, boat: Boat, camera: Camera, drive: DriveState, dt: number): void {
  // Throttle is a lever: W/S move it and it stays; Space pulls it to neutral.
  // The keys take over from the touch lever when used.
  // A gamepad's triggers move it as the keys do, at their rate times the pull (a key's and a
  // trigger's together at most the keys' rate).
  const lever = clamp((input.throttleUp ? 1 : 0) - (input.throttleDown ? 1 : 0) + input.padThrottle, -1, 1);
  if (input.cutPresses > 0 || lever !== 0) input.touchThrottle = null;
  if (input.cutPresses > 0) {
    boat.throttle = 0;
    input.cutPresses = 0;
  }
  if (input.touchThrottle !== null) boat.throttle = clamp(input.touchThrottle, -1, 1);
  if (lever !== 0) boat.throttle = clamp(boat.throttle + lever * DRIVE.throttleRate * dt, -1, 1);
  // The rudder is held: A/D push it over, and it comes back to centre when released.
  // A rudder set by code (setBoat) stays; one moved by the controls centres once let go.
  if (input.touchRudder !== null) {
    boat.rudder = clamp(input.touchRudder, -1, 1);
    drive.rudderHeld = true;
  } else if (input.left !== input.right) {
    boat.rudder = toward(boat.rudder, input.left ? -1 : 1, DRIVE.rudderRate * dt);
    drive.rudderHeld = true;
  } else if (input.padRudder !== 0) {
    // A stick moves the rudder toward where it points, at the keys' rate: full tilt is a key held.
    boat.rudder = toward(boat.rudder, clamp(input.padRudder, -1, 1), DRIVE.rudderRate * dt);
    drive.rudderHeld = true;
  } else if (drive.rudderHeld) {
    boat.rudder = toward(boat.rudder, 0, DRIVE.rudderReturnRate * dt);
    if (boat.rudder === 0) drive.rudderHeld = false;
  }

  if (input.cameraPresses % 2 === 1) camera.mode = camera.mode === 'first' ? 'chase' : 'first';
  input.cameraPresses = 0;
  drive.helpToggles += input.helpPresses;
  input.helpPresses = 0;

  if (input.lookDX !== 0 || input.lookDY !== 0) {
    // Moving the pointer right looks right (yaw is positive to the left); down looks down.
    camera.yawRad = wrapAngle(camera.yawRad - input.lookDX * DRIVE.lookRadPerPx);
    camera.pitchRad = clamp(camera.pitchRad - input.lookDY * DRIVE.lookRadPerPx, -PITCH_LIMIT_RAD, PITCH_LIMIT_RAD);
    input.lookDX = input.lookDY = 0;
    drive.sinceLookS = 0;
    drive.easeBack = true;
  } else if (!input.looking && !input.padLooking) {
    drive.sinceLookS += dt;
  }
  if (input.looking || input.padLooking) drive.sinceLookS = 0;
  if (input.wheel !== 0) {
    camera.distanceM = clamp(camera.distanceM * Math.exp(input.wheel * DRIVE.wheelZoomPerPx), CHASE_DISTANCE_M.min, CHASE_DISTANCE_M.max);
    input.wheel = 0;
  }
  // A released chase orbit eases back behind the boat.
  if (camera.mode === 'chase' && drive.easeBack && drive.sinceLookS > DRIVE.easeDelayS) {
    camera.yawRad *= Math.exp(-DRIVE.easeRate * dt);
    if (Math.abs(camera.yawRad) < 1e-3) {
      camera.yawRad = 0;
      drive.easeBack = false;
    }
  }
}
