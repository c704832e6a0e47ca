import { BoatSound, type SoundSource } from '../audio/boat-sound.ts';
import { Controls } from '../input/controls.ts';
import { Hud, type HudData } from './hud.ts';
import { TouchControls } from './touch-controls.ts';

/** What the page tells a Wakefield through the DOM. */
export interface BindingEvents {
  resized(): void;
  /** The page's visibility or the canvas's place in the viewport changed (see `paused`). */
  visibility(): void;
  contextLost(e: Event): void;
  contextRestored(): void;
}

/** How often the HUD's read-out is redrawn while the real-time loop runs (ms). */
const HUD_INTERVAL_MS = 200;
const NOT_SLOWED = { timeScale: 1, slowed: false };

/**
 * Everything a Wakefield hangs on the page: the controls (keyboard, pointer, touch, gamepad),
 * the HUD, the sound (src/audio/), and the observers that tell it of resizes, visibility, scrolling out of view and context
 * loss. DOM only: the handlers write state or call back; none touches GL.
 */
export class DomBindings {
  readonly controls: Controls | null;
  readonly sound: BoatSound;
  private padConnected = false;
  private readonly hud: Hud | null;
  private touch: TouchControls | null = null;
  /** The page is hidden, or the canvas is scrolled out of view. */
  hidden = false;
  offScreen = false;
  private hudShownAt = -1;
  private readonly resizeObserver: ResizeObserver | null;
  private readonly intersection: IntersectionObserver | null;
  private readonly off: (() => void)[] = [];
  private disposed = false;
  private readonly canvas: HTMLCanvasElement;
  private readonly hudData: HudData = { speedMps: 0, throttle: 0, headingRad: 0, camera: 'chase', fps: 0, timeScale: 1, slowed: false };
  /** The canvas's own inline opacity, put back when a lost context returns. */
  private opacityBeforeLoss = '';
  private lostShown = false;

  constructor(canvas: HTMLCanvasElement, options: { controls: boolean; hud: boolean; sound: 'on' | 'off' }, firstPerson: () => boolean, events: BindingEvents) {
    this.canvas = canvas;
    const host = canvas.parentElement;
    this.controls = options.controls ? new Controls(canvas, firstPerson) : null;
    if (this.controls && host) {
      const controls = this.controls;
      const showTouch = () => {
        if (!this.touch && !this.disposed) this.touch = new TouchControls(host, controls.state);
      };
      controls.onTouch = showTouch;
      if (globalThis.matchMedia?.('(pointer: coarse)').matches) showTouch();
    }
    this.hud = options.hud && host ? new Hud(host) : null;
    this.sound = new BoatSound(canvas.ownerDocument, options.sound === 'on');
    this.resizeObserver = typeof ResizeObserver === 'function' ? new ResizeObserver(() => events.resized()) : null;
    this.resizeObserver?.observe(canvas);
    const listen = (t: EventTarget, type: string, fn: (e: Event) => void) => {
      t.addEventListener(type, fn);
      this.off.push(() => t.removeEventListener(type, fn));
    };
    listen(canvas, 'webglcontextlost', (e) => events.contextLost(e));
    listen(canvas, 'webglcontextrestored', () => events.contextRestored());
    const doc = canvas.ownerDocument;
    listen(doc, 'visibilitychange', () => {
      this.hidden = doc.visibilityState === 'hidden';
      this.sound.setHidden(this.hidden || this.offScreen);
      events.visibility();
    });
    this.intersection =
      typeof IntersectionObserver === 'function'
        ? new IntersectionObserver((entries) => {
            const last = entries[entries.length - 1];
            if (!last) return;
            this.offScreen = !last.isIntersecting;
            this.sound.setHidden(this.hidden || this.offScreen);
            events.visibility();
          })
        : null;
    this.intersection?.observe(canvas);
  }

  /** Before a batch of fixed steps: the gamepad into the input state. */
  poll(): void {
    if (this.controls) this.padConnected = this.controls.poll(performance.now());
  }

  /**
   * After a frame: the help toggles the world counted, the read-out (a few times a second is
   * all it needs; `always` for manual-clock frames), and the touch lever's place.
   */
  frame(boat: SoundSource & { headingRad: number }, camera: HudData['camera'], fps: number, helpToggles: number, always: boolean, time: { timeScale: number; slowed: boolean } = NOT_SLOWED): void {
    this.sound.frame(boat, performance.now());
    if (this.hud) {
      this.hud.showPad(this.padConnected);
      for (let i = 0; i < helpToggles; i++) this.hud.toggleHelp();
      const now = performance.now();
      if (always || now - this.hudShownAt > HUD_INTERVAL_MS) {
        this.hudShownAt = now;
        const d = this.hudData;
        d.speedMps = boat.speedMps;
        d.throttle = boat.throttle;
        d.headingRad = boat.headingRad;
        d.camera = camera;
        d.fps = fps;
        d.timeScale = time.timeScale;
        d.slowed = time.slowed;
        this.hud.update(d);
      }
    }
    this.touch?.showThrottle(boat.throttle);
  }

  /**
   * While the context is lost the canvas shows the browser's broken-image mark on white: show
   * the host's own background behind the notice instead (opacity, not visibility: the canvas
   * keeps its layout and its focus, so the keys still reach it after the restore).
   */
  showLost(lost: boolean): void {
    if (lost === this.lostShown) return;
    this.lostShown = lost;
    if (lost) {
      this.opacityBeforeLoss = this.canvas.style.opacity;
      this.canvas.style.opacity = '0';
    } else {
      this.canvas.style.opacity = this.opacityBeforeLoss;
    }
  }

  dispose(): void {
    this.disposed = true;
    this.showLost(false);
    this.resizeObserver?.disconnect();
    this.intersection?.disconnect();
    for (const f of this.off) f();
    this.off.length = 0;
    this.controls?.dispose();
    this.sound.dispose();
    this.touch?.dispose();
    this.hud?.dispose();
  }
}
