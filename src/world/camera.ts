import * as mat4 from '../math/mat4.ts';
import type { CameraState } from '../types.ts';
import { wrapAngle } from '../math/scalar.ts';
import { describeValue, numberIn, objectArg } from '../validate.ts';


export const PITCH_LIMIT_RAD = 1.45;
export const CHASE_DISTANCE_M = { min: 5, max: 40, initial: 11 } as const;
/** The helm seat in the boat's frame (m): aft thwart, starboard of the tiller, eye height. */
export const SEAT_EYE = [0.35, 1.05, 1.45] as const;
export const CAMERA_FIELDS = ['mode', 'yawRad', 'pitchRad', 'distanceM'] as const;
/** What setCamera accepts; pitch and distance are the limits the controls keep to. */
export const CAMERA_RANGES = {
  yawRad: { min: -1e4, max: 1e4, unit: 'rad' },
  pitchRad: { min: -PITCH_LIMIT_RAD, max: PITCH_LIMIT_RAD, unit: 'rad' },
  distanceM: { min: CHASE_DISTANCE_M.min, max: CHASE_DISTANCE_M.max, unit: 'm' },
} as const;
export const FOV_Y_RAD = (55 * Math.PI) / 180;

/** The pose the renderer needs; written into, never reallocated. */
export interface View {
  /** Eye position, world, in doubles: the renderers subtract their origins from it. */
  readonly eye: Float64Array;
  /** Unit view direction (world). */
  readonly dir: Float32Array;
  readonly view: Float32Array;
  readonly proj: Float32Array;
  readonly viewProj: Float32Array;
  /** The view's rotation only, times proj: what the sky is drawn with. */
  readonly viewRotProj: Float32Array;
  near: number;
  far: number;
  aspect: number;
}

export function createView(): View {
  return {
    eye: new Float64Array(3),
    dir: new Float32Array(3),
    view: mat4.create(),
    proj: mat4.create(),
    viewProj: mat4.create(),
    viewRotProj: mat4.create(),
    near: 0.1,
    far: 20000,
    aspect: 1,
  };
}

export class Camera implements CameraState {
  mode: 'first' | 'chase' = 'chase';
  yawRad = 0;
  pitchRad = -0.22;
  distanceM: number = CHASE_DISTANCE_M.initial;

  /**
   * Sets any of the public fields, all or none: every value is checked before any is applied.
   * @throws {TypeError} for a non-object, an unknown field, a non-number or an unknown mode;
   *   {RangeError} for a number outside its range.
   */
  set(state: unknown): void {
    const s = objectArg<CameraState>('setCamera', 'state', state, CAMERA_FIELDS);
    if (s.mode !== undefined && s.mode !== 'first' && s.mode !== 'chase') {
      throw new TypeError(`setCamera: mode must be 'first' or 'chase' (got ${describeValue(s.mode)}).`);
    }
    const yaw = s.yawRad === undefined ? this.yawRad : numberIn('setCamera', 'yawRad', s.yawRad, CAMERA_RANGES.yawRad);
    const pitch = s.pitchRad === undefined ? this.pitchRad : numberIn('setCamera', 'pitchRad', s.pitchRad, CAMERA_RANGES.pitchRad);
    const dist = s.distanceM === undefined ? this.distanceM : numberIn('setCamera', 'distanceM', s.distanceM, CAMERA_RANGES.distanceM);
    if (s.mode !== undefined) this.mode = s.mode;
    this.yawRad = wrapAngle(yaw);
    this.pitchRad = pitch;
    this.distanceM = dist;
  }

  public(): CameraState {
    return { mode: this.mode, yawRad: this.yawRad, pitchRad: this.pitchRad, distanceM: this.distanceM };
  }
}

const tmpRot = mat4.create();
const tmpTarget = new Float32Array(3);
const UP = new Float32Array([0, 1, 0]);

/**
 * Places the camera for a boat pose (x, z, heading, roll, trim) and writes view and projection.
 * First person rides the boat (seat in the boat's frame, rolling and trimming with it); chase
 * stays level and looks at the boat.
 */
export function updateView(
  out: View,
  cam: CameraState,
  boatX: number,
  boatZ: number,
  headingRad: number,
  aspect: number,
): void {
  const yaw = headingRad + cam.yawRad;
  const cp = Math.cos(cam.pitchRad);
  const dx = -Math.sin(yaw) * cp;
  const dy = Math.sin(cam.pitchRad);
  const dz = -Math.cos(yaw) * cp;
  if (cam.mode === 'first') {
    const c = Math.cos(headingRad);
    const s = Math.sin(headingRad);
    // Boat frame → world: rotate by heading about +y (x' = x c + z s, z' = -x s + z c).
    const [sx, sy, sz] = SEAT_EYE;
    out.eye[0] = boatX + sx * c + sz * s;
    out.eye[1] = sy;
    out.eye[2] = boatZ - sx * s + sz * c;
    out.near = 0.08;
  } else {
    // Behind the look direction, aimed a little above the boat's deck.
    const lookY = 0.9;
    out.eye[0] = boatX - dx * cam.distanceM;
    out.eye[1] = Math.max(0.6, lookY - dy * cam.distanceM);
    out.eye[2] = boatZ - dz * cam.distanceM;
    out.near = 0.25;
  }
  out.dir[0] = dx;
  out.dir[1] = dy;
  out.dir[2] = dz;
  tmpTarget[0] = out.eye[0] + dx;
  tmpTarget[1] = out.eye[1] + dy;
  tmpTarget[2] = out.eye[2] + dz;
  // lookAt only reads the eye's three numbers; a Float64Array serves.
  mat4.lookAt(out.view, out.eye, tmpTarget, UP);
  out.aspect = aspect;
  mat4.perspective(out.proj, FOV_Y_RAD, aspect, out.near, out.far);
  mat4.multiply(out.viewProj, out.proj, out.view);
  mat4.copy(tmpRot, out.view);
  tmpRot[12] = tmpRot[13] = tmpRot[14] = 0;
  mat4.multiply(out.viewRotProj, out.proj, tmpRot);
}
