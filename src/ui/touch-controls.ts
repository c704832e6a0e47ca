import type { InputState } from '../input/input-state.ts';

/**
 * On-screen controls for phones and tablets: a throttle lever on the left (it stays where it
 * is left), a rudder pad on the right (it centres when released), and two buttons in the top
 * right corner for what the keys C and H do (camera, help). Made on the first touch, or at once
 * where the main pointer is coarse, so none of it shows with a mouse. They write only into the
 * InputState (the buttons count presses, as the keys do); the lever shows the boat's throttle
 * however it was set (keys, setBoat) while no finger holds it.
 */
/** The class of the camera and help buttons' box; the HUD keeps the help overlay clear of it. */
export const TOUCH_BUTTONS_CLASS = 'wf-touch-buttons';
/** The buttons' size in CSS pixels (a touch target of at least 44 × 44). */
export const TOUCH_BUTTON_PX = 48;

export class TouchControls {
  readonly root: HTMLElement;
  private readonly off: (() => void)[] = [];
  private readonly leverKnob: HTMLElement;
  /** The camera and help buttons (top right). */
  readonly buttons: HTMLElement;
  private leverHeld = false;
  private shownThrottle = Number.NaN;

  constructor(host: HTMLElement, input: InputState) {
    const doc = host.ownerDocument;
    this.root = doc.createElement('div');
    this.root.className = 'wf-touch';
    Object.assign(this.root.style, { position: 'absolute', inset: '0', pointerEvents: 'none' });
    const track = (vertical: boolean) => {
      const t = doc.createElement('div');
      Object.assign(t.style, {
        position: 'absolute', bottom: '24px', [vertical ? 'left' : 'right']: '24px',
        width: vertical ? '56px' : '180px', height: vertical ? '180px' : '56px', borderRadius: '28px',
        background: 'rgba(10, 20, 35, 0.35)', border: '2px solid rgba(255, 255, 255, 0.5)', pointerEvents: 'auto', touchAction: 'none',
      });
      const knob = doc.createElement('div');
      Object.assign(knob.style, {
        position: 'absolute', width: '48px', height: '48px', borderRadius: '24px', background: 'rgba(255, 255, 255, 0.85)',
        left: vertical ? '2px' : '64px', top: vertical ? '64px' : '2px', pointerEvents: 'none',
      });
      t.append(knob);
      this.root.append(t);
      return { t, knob };
    };
    const lever = track(true);
    const pad = track(false);
    const value = (e: PointerEvent, el: HTMLElement, vertical: boolean): number => {
      const r = el.getBoundingClientRect();
      const f = vertical ? 1 - (e.clientY - r.top) / r.height : (e.clientX - r.left) / r.width;
      return Math.max(-1, Math.min(1, f * 2 - 1));
    };
    const place = TouchControls.place;
    const bind = (el: HTMLElement, knob: HTMLElement, vertical: boolean, set: (v: number | null) => void, centre: boolean) => {
      const move = (e: PointerEvent) => {
        if (!el.hasPointerCapture(e.pointerId)) return;
        const v = value(e, el, vertical);
        set(v);
        place(knob, v, vertical);
      };
      const down = (e: PointerEvent) => {
        e.stopPropagation();
        el.setPointerCapture(e.pointerId);
        if (vertical) this.leverHeld = true;
        move(e);
      };
      const up = (e: PointerEvent) => {
        if (el.hasPointerCapture(e.pointerId)) el.releasePointerCapture(e.pointerId);
        if (vertical) this.leverHeld = false;
        // The lever stays where it was left (its value stands); the pad centres.
        if (centre) {
          set(null);
          place(knob, 0, vertical);
        }
      };
      el.addEventListener('pointerdown', down);
      el.addEventListener('pointermove', move);
      el.addEventListener('pointerup', up);
      el.addEventListener('pointercancel', up);
      this.off.push(() => {
        el.removeEventListener('pointerdown', down);
        el.removeEventListener('pointermove', move);
        el.removeEventListener('pointerup', up);
        el.removeEventListener('pointercancel', up);
      });
    };
    bind(lever.t, lever.knob, true, (v) => (input.touchThrottle = v), false);
    bind(pad.t, pad.knob, false, (v) => (input.touchRudder = v), true);
    this.leverKnob = lever.knob;

    // Top right: clear of the lever and the pad (bottom corners) and of the read-out (top
    // left); the help overlay moves down out of their way (Hud.placeHelp).
    this.buttons = doc.createElement('div');
    this.buttons.className = TOUCH_BUTTONS_CLASS;
    Object.assign(this.buttons.style, { position: 'absolute', top: '10px', right: '10px', display: 'flex', gap: '8px', pointerEvents: 'none' });
    const button = (cls: string, label: string, name: string, press: () => void) => {
      const b = doc.createElement('button');
      b.type = 'button';
      b.className = cls;
      b.textContent = label;
      b.setAttribute('aria-label', name);
      b.title = name;
      // Not in the tab order, and a tap does not take the focus: the canvas keeps it, so the
      // keys (a tablet's keyboard) keep working and nothing held is released by a blur.
      b.tabIndex = -1;
      Object.assign(b.style, {
        width: `${TOUCH_BUTTON_PX}px`, height: `${TOUCH_BUTTON_PX}px`, margin: '0', padding: '0', borderRadius: '24px',
        background: 'rgba(10, 20, 35, 0.35)', border: '2px solid rgba(255, 255, 255, 0.5)', color: '#f3f6fa',
        font: '600 15px/1 system-ui, sans-serif', pointerEvents: 'auto', touchAction: 'manipulation', userSelect: 'none', cursor: 'pointer',
      });
      // The browser's own tap highlight is a square around a round button: show a press instead.
      b.style.setProperty('-webkit-tap-highlight-color', 'transparent');
      const lit = (on: boolean) => (b.style.background = on ? 'rgba(255, 255, 255, 0.45)' : 'rgba(10, 20, 35, 0.35)');
      const down = (e: PointerEvent) => {
        e.stopPropagation();
        e.preventDefault();
        lit(true);
      };
      const up = () => lit(false);
      // A press is a count in the input state, like a key's; the fixed step acts on it.
      const click = (e: MouseEvent) => {
        e.stopPropagation();
        press();
      };
      const events: [string, EventListener][] = [
        ['pointerdown', down as EventListener], ['click', click as EventListener],
        ['pointerup', up], ['pointercancel', up], ['pointerleave', up],
      ];
      for (const [t, f] of events) b.addEventListener(t, f);
      this.off.push(() => {
        for (const [t, f] of events) b.removeEventListener(t, f);
      });
      this.buttons.append(b);
    };
    button('wf-touch-camera', 'cam', 'Switch camera (first person / chase)', () => input.cameraPresses++);
    button('wf-touch-help', '?', 'Show or hide the help', () => input.helpPresses++);
    this.root.append(this.buttons);
    host.append(this.root);
  }

  /** Knob position for a value −1 … 1 along a 180 px track (48 px knob, 2 px inset). */
  private static place(knob: HTMLElement, v: number, vertical: boolean): void {
    const px = `${Math.round(((vertical ? -v : v) + 1) * 0.5 * 132)}px`;
    if (vertical) knob.style.top = px;
    else knob.style.left = px;
  }

  /** Called each frame: the lever follows the throttle unless a finger is on it. */
  showThrottle(throttle: number): void {
    if (this.leverHeld || throttle === this.shownThrottle) return;
    this.shownThrottle = throttle;
    TouchControls.place(this.leverKnob, throttle, true);
  }

  dispose(): void {
    for (const f of this.off) f();
    this.root.remove();
  }
}
