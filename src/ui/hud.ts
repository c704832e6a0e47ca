import { TOUCH_BUTTONS_CLASS } from './touch-controls.ts';

/**
 * The HUD (speed in knots and m/s, throttle, heading, camera, fps) and the help overlay that
 * lists every control. DOM only; styled through the CSSOM (element.style), so it works under a
 * strict Content Security Policy without inline styles.
 *
 * Its hint names the input in use: "H: help" with keys and mouse, "tap ? for help" once touch
 * is (the ? button of the touch controls). It learns which from the events on its host (a
 * listener that only records, read at the next update), so whoever makes it passes nothing more.
 */
export interface HudData {
  speedMps: number;
  throttle: number;
  headingRad: number;
  camera: 'first' | 'chase';
  fps: number;
  /** The real-time loop's simulation speed (1: real time), and whether it ran slow at all. */
  timeScale: number;
  slowed: boolean;
}

export const CONTROLS_HELP: [string, string][] = [
  ['W / ↑', 'throttle up (hold)'],
  ['S / ↓', 'throttle down, then astern (hold)'],
  ['A / ←', 'rudder left (hold; centres when released)'],
  ['D / →', 'rudder right (hold)'],
  ['Space', 'throttle to neutral'],
  ['C', 'first person / chase camera'],
  ['Drag', 'look around (chase: orbit; eases back behind the boat)'],
  ['Click', 'first person: lock the pointer (Esc releases it)'],
  ['Wheel', 'chase distance'],
  ['Touch', 'lever on the left: throttle; pad on the right: rudder; drag: look; cam and ? (top right): camera and help'],
  ['H', 'show or hide this help'],
];

/** A gamepad's controls (standard mapping), shown while one is connected. */
export const PAD_HELP: [string, string][] = [
  ['Left stick', 'rudder'],
  ['RT / LT', 'throttle up / down, then astern (hold)'],
  ['Right stick', 'look around'],
  ['A', 'first person / chase camera'],
  ['B', 'throttle to neutral'],
  ['Start', 'show or hide this help'],
];

const MPS_TO_KNOTS = 1.943844;

export const HINT_KEYS = 'H: help';
/** A box on the host the help overlay keeps clear of, as of the touch buttons. */
export const HUD_AVOID_CLASS = 'wf-hud-avoid';
export const HINT_TOUCH = 'tap ? for help';

function style(el: HTMLElement, s: Partial<CSSStyleDeclaration>): HTMLElement {
  Object.assign(el.style, s);
  return el;
}

export class Hud {
  readonly root: HTMLElement;
  readonly help: HTMLElement;
  private readonly lines: HTMLElement;
  private readonly hint: HTMLElement;
  private readonly host: HTMLElement;
  private readonly padHelp: HTMLElement;
  private padShown = false;
  private readonly off: (() => void)[] = [];
  private lastText = '';
  /** The input last used: touch, or keys and mouse. A coarse main pointer starts as touch. */
  private touchInUse: boolean;
  /** The input changed (or the touch controls may have appeared): hint and help to look at. */
  private inputDirty = true;

  constructor(host: HTMLElement) {
    const doc = host.ownerDocument;
    this.host = host;
    this.touchInUse = globalThis.matchMedia?.('(pointer: coarse)').matches ?? false;
    this.root = style(doc.createElement('div'), {
      position: 'absolute', left: '10px', top: '10px', padding: '6px 10px', borderRadius: '6px',
      background: 'rgba(10, 20, 35, 0.55)', color: '#f3f6fa', font: '12px/1.45 ui-monospace, Menlo, Consolas, monospace',
      pointerEvents: 'none', whiteSpace: 'pre', userSelect: 'none',
    });
    this.root.className = 'wf-hud';
    this.lines = doc.createElement('div');
    this.hint = style(doc.createElement('div'), { opacity: '0.75' });
    this.hint.className = 'wf-hint';
    this.hint.textContent = HINT_KEYS;
    this.root.append(this.lines, this.hint);
    // Capture: the touch controls stop their events from bubbling. A pen leaves it as it was.
    const seen = (touch: boolean) => {
      this.touchInUse = touch;
      this.inputDirty = true;
    };
    const pointer = (e: PointerEvent) => {
      if (e.pointerType === 'touch') seen(true);
      else if (e.pointerType === 'mouse') seen(false);
    };
    const key = () => {
      if (this.touchInUse) seen(false);
    };
    host.addEventListener('pointerdown', pointer, true);
    host.addEventListener('keydown', key, true);
    this.off.push(() => {
      host.removeEventListener('pointerdown', pointer, true);
      host.removeEventListener('keydown', key, true);
    });
    this.help = style(doc.createElement('div'), {
      position: 'absolute', right: '10px', top: '10px', maxWidth: 'min(26rem, calc(100% - 20px))', boxSizing: 'border-box',
      padding: '10px 14px', borderRadius: '8px', background: 'rgba(10, 20, 35, 0.85)', color: '#f3f6fa', font: '13px/1.5 system-ui, sans-serif', pointerEvents: 'none',
    });
    this.help.className = 'wf-help';
    this.help.hidden = true;
    const title = style(doc.createElement('strong'), { display: 'block', marginBottom: '4px' });
    title.textContent = 'Controls';
    // Two columns, so a description that wraps stays in its own column.
    const grid = (rows: [string, string][]) => {
      const table = style(doc.createElement('div'), { display: 'grid', gridTemplateColumns: 'auto 1fr', columnGap: '12px' });
      for (const [k, what] of rows) addRow(table, k, what);
      return table;
    };
    const table = grid(CONTROLS_HELP);
    table.className = 'wf-help-keys';
    this.padHelp = doc.createElement('div');
    this.padHelp.className = 'wf-help-pad';
    this.padHelp.hidden = true;
    const padTitle = style(doc.createElement('strong'), { display: 'block', margin: '8px 0 4px' });
    padTitle.textContent = 'Gamepad';
    this.padHelp.append(padTitle, grid(PAD_HELP));
    this.help.append(title, table, this.padHelp);
    host.append(this.root, this.help);
  }

  update(d: HudData): void {
    const deg = ((((-d.headingRad * 180) / Math.PI) % 360) + 360) % 360; // compass: clockwise from −z
    const text =
      `${(Math.abs(d.speedMps) * MPS_TO_KNOTS).toFixed(1).padStart(5)} kn  ${d.speedMps.toFixed(1).padStart(5)} m/s\n` +
      `throttle ${Math.round(d.throttle * 100).toString().padStart(4)}%\n` +
      `heading  ${Math.round(deg).toString().padStart(3, '0')}°\n` +
      `camera   ${d.camera === 'first' ? 'first person' : 'chase'}\n` +
      `${d.fps > 0 ? d.fps.toFixed(0) : '–'} fps` +
      // The policy of src/governor.ts at work, so slow motion is never unexplained.
      (d.slowed ? `  slow motion${d.timeScale < 1 ? ` ×${d.timeScale.toFixed(2)}` : ''}` : '');
    if (text !== this.lastText) {
      this.lines.textContent = text;
      this.lastText = text;
    }
    if (this.inputDirty) {
      this.inputDirty = false;
      // "tap ?" only where there is a ? to tap (the touch controls, made on the first touch).
      const hint = this.touchInUse && this.host.querySelector(`.${TOUCH_BUTTONS_CLASS}`) ? HINT_TOUCH : HINT_KEYS;
      if (this.hint.textContent !== hint) this.hint.textContent = hint;
      // The touch buttons may have just appeared where the open help is.
      if (!this.help.hidden) this.placeHelp();
    }
  }

  /** The gamepad's rows show while one is connected. */
  showPad(connected: boolean): void {
    if (connected === this.padShown) return;
    this.padShown = connected;
    this.padHelp.hidden = !connected;
  }

  /** The touch buttons and any box the page marks with HUD_AVOID_CLASS, as one rectangle. */
  private touchButtons(): DOMRect | null {
    let l = Infinity, t = Infinity, r = -Infinity, b = -Infinity;
    for (const el of Array.from(this.host.querySelectorAll<HTMLElement>(`.${TOUCH_BUTTONS_CLASS}, .${HUD_AVOID_CLASS}`))) {
      const box = el.getBoundingClientRect();
      if (box.width === 0) continue;
      l = Math.min(l, box.left);
      t = Math.min(t, box.top);
      r = Math.max(r, box.right);
      b = Math.max(b, box.bottom);
    }
    return r > l ? new DOMRect(l, t, r - l, b - t) : null;
  }

  toggleHelp(): void {
    this.help.hidden = !this.help.hidden;
    if (!this.help.hidden) this.placeHelp();
  }

  /**
   * Beside the read-out where there is room, else under it (a phone held upright), and under
   * the touch buttons where it would cover them: one layout read when the help opens (or the
   * touch controls appear), none per frame.
   */
  private placeHelp(): void {
    this.help.style.top = '10px';
    const readout = this.root.getBoundingClientRect();
    let top = 10;
    if (this.help.getBoundingClientRect().left < readout.right + 8) {
      top = this.root.offsetTop + this.root.offsetHeight + 8;
      this.help.style.top = `${top}px`;
    }
    const buttons = this.touchButtons();
    const help = this.help.getBoundingClientRect();
    if (buttons && buttons.width > 0 && overlaps(help, buttons)) {
      // Move it down by as much as it reaches into them, plus a gap.
      this.help.style.top = `${top + buttons.bottom + 8 - help.top}px`;
    }
  }

  dispose(): void {
    for (const f of this.off) f();
    this.off.length = 0;
    this.root.remove();
    this.help.remove();
  }
}

/** Adds a row to the help's table of controls under `host`, where it has one (a page's own key). */
export function addHelpRow(host: HTMLElement, key: string, what: string): void {
  const table = host.querySelector<HTMLElement>('.wf-help-keys');
  if (table) addRow(table, key, what);
}

function addRow(table: HTMLElement, k: string, what: string): void {
  const doc = table.ownerDocument;
  const key = style(doc.createElement('span'), { fontWeight: '600', whiteSpace: 'nowrap' });
  key.textContent = k;
  const text = doc.createElement('span');
  text.textContent = what;
  table.append(key, text);
}

function overlaps(a: DOMRect, b: DOMRect): boolean {
  return a.left < b.right && b.left < a.right && a.top < b.bottom && b.top < a.bottom;
}
