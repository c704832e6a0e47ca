/**
 * Input is state, not action (docs/conventions.md, 12): DOM handlers only write here; the world's fixed
 * step reads it (src/world/drive.ts). Nothing in a handler touches GL or moves the boat.
 */
export interface InputState {
  /** Keys held (by KeyboardEvent.code meaning, so any keyboard layout works). */
  throttleUp: boolean;
  throttleDown: boolean;
  left: boolean;
  right: boolean;
  /** Presses not yet handled (edges). */
  cutPresses: number;
  cameraPresses: number;
  helpPresses: number;
  /** Look movement (CSS pixels) not yet applied. */
  lookDX: number;
  lookDY: number;
  /** Wheel movement (pixels) not yet applied. */
  wheel: number;
  /** A pointer is dragging the view (the chase camera waits before easing back). */
  looking: boolean;
  /** On-screen controls: throttle lever −1..1 (null: not touched) and rudder −1..1 while held. */
  touchThrottle: number | null;
  touchRudder: number | null;
  /**
   * A gamepad (src/input/gamepad.ts): the rudder the left stick asks for (−1 … 1, 0 at rest),
   * the throttle lever's speed from the triggers (−1 … 1 of the keys' rate), and whether the
   * right stick is looking.
   */
  padRudder: number;
  padThrottle: number;
  padLooking: boolean;
}

export function createInputState(): InputState {
  return {
    throttleUp: false,
    throttleDown: false,
    left: false,
    right: false,
    cutPresses: 0,
    cameraPresses: 0,
    helpPresses: 0,
    lookDX: 0,
    lookDY: 0,
    wheel: 0,
    looking: false,
    touchThrottle: null,
    touchRudder: null,
    padRudder: 0,
    padThrottle: 0,
    padLooking: false,
  };
}

/** Forgets held keys (focus lost: a key released elsewhere must not stay down). */
export function releaseAll(s: InputState): void {
  s.throttleUp = s.throttleDown = s.left = s.right = false;
  s.looking = false;
  s.touchRudder = null;
  s.padRudder = s.padThrottle = 0;
  s.padLooking = false;
}
