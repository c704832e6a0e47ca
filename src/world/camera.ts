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
const tmpUp = new Float32Array(3);
const UP = new Float32Array([0, 1, 0]);

/** How the water moves the cameras (world.ts eases these): rise (m), pitch bow up and roll starboard down (rad). */
export interface CameraRide {
  heaveM: number;
  pitchRad: number;
  rollRad: number;
}
const CALM: CameraRide = { heaveM: 0, pitchRad: 0, rollRad: 0 };
/** The chase camera keeps this far above the sea under it (m). */
const CHASE_CLEARANCE_M = 0.5;

/** v (boat frame: x starboard, y up, z aft) pitched bow up by p, rolled starboard down by r, then turned by heading h. */
function boatToWorld(out: Float32Array | Float64Array, x: number, y: number, z: number, h: number, p: number, r: number): void {
  const cr = Math.cos(r), sr = Math.sin(r), cp = Math.cos(p), sp = Math.sin(p), ch = Math.cos(h), sh = Math.sin(h);
  // Roll (about the fore-and-aft axis), then pitch (about the athwartship axis), as the hull is drawn.
  const x1 = x * cr + y * sr, y1 = -x * sr + y * cr;
  const y2 = y1 * cp - z * sp, z2 = y1 * sp + z * cp;
  out[0] = x1 * ch + z2 * sh;
  out[1] = y2;
  out[2] = -x1 * sh + z2 * ch;
}

/**
 * Places the camera for a boat pose (x, z, heading) and how the water moves it (`ride`), and
 * writes view and projection. First person rides the boat: the seat in the boat's frame, moved
 * with the hull's heave, pitch and roll (`ride`, the first person's eased share), the view
 * turning with it. Chase rises and falls with the eased heave, stays level, looks at the boat,
 * and keeps above the sea under it (`floorAt`, the sea's height there, when given).
 */
export function updateView(
  out: View,
  cam: CameraState,
  boatX: number,
  boatZ: number,
  headingRad: number,
  aspect: number,
  ride: CameraRide = CALM,
  floorAt?: (x: number, z: number) => number,
): void {
  const cp = Math.cos(cam.pitchRad);
  let dx: number, dy: number, dz: number;
  let up: Float32Array = UP;
  if (cam.mode === 'first') {
    const [sx, sy, sz] = SEAT_EYE;
    boatToWorld(out.eye, sx, sy, sz, headingRad, ride.pitchRad, ride.rollRad);
    out.eye[0] += boatX;
    out.eye[1] += ride.heaveM;
    out.eye[2] += boatZ;
    // The look direction in the boat's frame, then the hull's attitude and heading.
    boatToWorld(tmpTarget, -Math.sin(cam.yawRad) * cp, Math.sin(cam.pitchRad), -Math.cos(cam.yawRad) * cp, headingRad, ride.pitchRad, ride.rollRad);
    dx = tmpTarget[0]!;
    dy = tmpTarget[1]!;
    dz = tmpTarget[2]!;
    if (ride.pitchRad !== 0 || ride.rollRad !== 0) {
      boatToWorld(tmpUp, 0, 1, 0, headingRad, ride.pitchRad, ride.rollRad);
      up = tmpUp;
    }
    out.near = 0.08;
  } else {
    const yaw = headingRad + cam.yawRad;
    dx = -Math.sin(yaw) * cp;
    dy = Math.sin(cam.pitchRad);
    dz = -Math.cos(yaw) * cp;
    // Behind the look direction, aimed a little above the boat's deck.
    const lookY = 0.9;
    out.eye[0] = boatX - dx * cam.distanceM;
    out.eye[1] = Math.max(0.6, lookY - dy * cam.distanceM) + ride.heaveM;
    out.eye[2] = boatZ - dz * cam.distanceM;
    if (floorAt) out.eye[1] = Math.max(out.eye[1], floorAt(out.eye[0], out.eye[2]) + CHASE_CLEARANCE_M);
    out.near = 0.25;
  }
  out.dir[0] = dx;
  out.dir[1] = dy;
  out.dir[2] = dz;
  tmpTarget[0] = out.eye[0] + dx;
  tmpTarget[1] = out.eye[1] + dy;
  tmpTarget[2] = out.eye[2] + dz;
  // lookAt only reads the eye's three numbers; a Float64Array serves.
  mat4.lookAt(out.view, out.eye, tmpTarget, up);
  out.aspect = aspect;
  mat4.perspective(out.proj, FOV_Y_RAD, aspect, out.near, out.far);
  mat4.multiply(out.viewProj, out.proj, out.view);
  mat4.copy(tmpRot, out.view);
  tmpRot[12] = tmpRot[13] = tmpRot[14] = 0;
  mat4.multiply(out.viewRotProj, out.proj, tmpRot);
}
