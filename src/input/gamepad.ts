import type { InputState } from './input-state.ts';

/**
 * A gamepad with the standard mapping (the W3C Gamepad API's "standard" layout, what browsers
 * give Xbox- and PlayStation-style pads) → InputState, read by polling before each batch of
 * fixed steps (the pad has no events for its sticks) once the window has said one is connected. The left stick's x is the rudder, the right
 * trigger moves the throttle lever ahead and the left one astern (as W and S do, at their rate
 * times the pull), the right stick looks, A (the bottom face button) switches the camera, B
 * pulls the throttle to neutral, Start shows the help. Keys and touch work beside it.
 *
 *     const pad = new GamepadReader(window);
 *     pad.poll(input, performance.now());   // before the steps; true while a pad is connected
 *     pad.dispose();
 */

/** Standard-mapping indices. */
const AXIS_LEFT_X = 0;
const AXIS_RIGHT_X = 2;
const AXIS_RIGHT_Y = 3;
const BUTTON_A = 0;
const BUTTON_B = 1;
const BUTTON_LT = 6;
const BUTTON_RT = 7;
const BUTTON_START = 9;

/** Stick travel ignored about the centre: a stick at rest is rarely at exactly 0. */
export const PAD_DEAD_ZONE = 0.18;
/** Trigger travel ignored at rest. */
export const TRIGGER_DEAD_ZONE = 0.06;
/** A button counts as pressed past this. */
const PRESSED = 0.5;
/** How fast the right stick looks at full tilt, in the pointer's pixels per second. */
export const PAD_LOOK_PX_PER_S = 520;
/** The longest gap between polls (s) counted for looking (a pause must not spin the view). */
const MAX_POLL_S = 0.1;

/** A value with its dead zone taken out and the rest rescaled to 0 … 1 (sign kept). */
export function deadZone(v: number, zone: number): number {
  const a = Math.abs(v);
  if (!(a > zone)) return 0;
  return Math.sign(v) * Math.min(1, (a - zone) / (1 - zone));
}

function button(pad: Gamepad, i: number): number {
  const b = pad.buttons[i];
  if (!b) return 0;
  // A digital button may report pressed with a value of 0.
  return b.pressed && !(b.value > 0) ? 1 : b.value;
}

function axis(pad: Gamepad, i: number): number {
  const v = pad.axes[i];
  return typeof v === 'number' && Number.isFinite(v) ? v : 0;
}

/** Reads the first connected standard-mapping pad into an InputState. */
export class GamepadReader {
  private readonly nav: Navigator;
  private readonly held: boolean[] = [false, false, false];
  private lastMs = Number.NaN;
  /** Whether a pad was connected at the last poll. */
  connected = false;

  /** Pads the window said were connected and not yet gone: none, no polling at all. */
  private seen = 0;
  private readonly win: Window | null;
  private readonly connect = (): void => void this.seen++;
  private readonly disconnect = (): void => void (this.seen = Math.max(0, this.seen - 1));

  constructor(win: Window | null) {
    this.win = win;
    this.nav = win?.navigator ?? ({} as Navigator);
    // Browsers hand a pad to a page (and fire this) once it is used while the page is open, so
    // there is nothing to read before; the first poll after it picks the pad up.
    win?.addEventListener('gamepadconnected', this.connect);
    win?.addEventListener('gamepaddisconnected', this.disconnect);
    // A pad the page already has (one made again after a setting changed, say).
    this.seen = 1;
    this.seen = this.find() ? 1 : 0;
  }

  dispose(): void {
    this.win?.removeEventListener('gamepadconnected', this.connect);
    this.win?.removeEventListener('gamepaddisconnected', this.disconnect);
  }

  private find(): Gamepad | null {
    if (this.seen === 0 || typeof this.nav.getGamepads !== 'function') return null;
    let pads: ReadonlyArray<Gamepad | null>;
    try {
      pads = this.nav.getGamepads();
    } catch {
      // A document the Gamepad API is denied to (a permissions policy).
      return null;
    }
    for (const p of pads) if (p && p.connected && p.mapping === 'standard') return p;
    return null;
  }

  /** Writes the pad's state into `s`; true while a pad is connected. */
  poll(s: InputState, nowMs: number): boolean {
    const pad = this.find();
    const dt = Math.min(Math.max((nowMs - this.lastMs) / 1000, 0), MAX_POLL_S) || 0;
    this.lastMs = nowMs;
    if (!pad) {
      if (this.connected) this.release(s);
      this.connected = false;
      return false;
    }
    this.connected = true;
    s.padRudder = deadZone(axis(pad, AXIS_LEFT_X), PAD_DEAD_ZONE);
    s.padThrottle = deadZone(button(pad, BUTTON_RT), TRIGGER_DEAD_ZONE) - deadZone(button(pad, BUTTON_LT), TRIGGER_DEAD_ZONE);
    const lx = deadZone(axis(pad, AXIS_RIGHT_X), PAD_DEAD_ZONE);
    const ly = deadZone(axis(pad, AXIS_RIGHT_Y), PAD_DEAD_ZONE);
    s.padLooking = lx !== 0 || ly !== 0;
    s.lookDX += lx * PAD_LOOK_PX_PER_S * dt;
    s.lookDY += ly * PAD_LOOK_PX_PER_S * dt;
    // Presses are edges, counted as the keys count theirs.
    if (this.edge(pad, BUTTON_A, 0)) s.cameraPresses++;
    if (this.edge(pad, BUTTON_B, 1)) s.cutPresses++;
    if (this.edge(pad, BUTTON_START, 2)) s.helpPresses++;
    return true;
  }

  private edge(pad: Gamepad, b: number, i: number): boolean {
    const down = button(pad, b) > PRESSED;
    const edge = down && !this.held[i];
    this.held[i] = down;
    return edge;
  }

  private release(s: InputState): void {
    s.padRudder = 0;
    s.padThrottle = 0;
    s.padLooking = false;
    this.held.fill(false);
  }
}
