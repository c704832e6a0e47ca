/**
 * The HUD (speed in knots and m/s, throttle, heading, camera, fps) and the help overlay that
 * lists every control. DOM only; styled through the CSSOM (element.style), so it works under a
 * strict Content Security Policy without inline styles.
 */
export interface HudData {
  speedMps: number;
  throttle: number;
  headingRad: number;
  camera: 'first' | 'chase';
  fps: number;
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
  ['Touch', 'lever on the left: throttle; pad on the right: rudder; drag: look'],
  ['H', 'show or hide this help'],
];

const MPS_TO_KNOTS = 1.943844;

function style(el: HTMLElement, s: Partial<CSSStyleDeclaration>): HTMLElement {
  Object.assign(el.style, s);
  return el;
}

export class Hud {
  readonly root: HTMLElement;
  readonly help: HTMLElement;
  private readonly lines: HTMLElement;
  private lastText = '';

  constructor(host: HTMLElement) {
    const doc = host.ownerDocument;
    this.root = style(doc.createElement('div'), {
      position: 'absolute', left: '10px', top: '10px', padding: '6px 10px', borderRadius: '6px',
      background: 'rgba(10, 20, 35, 0.55)', color: '#f3f6fa', font: '12px/1.45 ui-monospace, Menlo, Consolas, monospace',
      pointerEvents: 'none', whiteSpace: 'pre', userSelect: 'none',
    });
    this.root.className = 'wf-hud';
    this.lines = doc.createElement('div');
    const hint = style(doc.createElement('div'), { opacity: '0.75' });
    hint.textContent = 'H: help';
    this.root.append(this.lines, hint);
    this.help = style(doc.createElement('div'), {
      position: 'absolute', right: '10px', top: '10px', maxWidth: 'min(26rem, calc(100% - 20px))', boxSizing: 'border-box',
      padding: '10px 14px', borderRadius: '8px', background: 'rgba(10, 20, 35, 0.85)', color: '#f3f6fa', font: '13px/1.5 system-ui, sans-serif', pointerEvents: 'none',
    });
    this.help.className = 'wf-help';
    this.help.hidden = true;
    const title = style(doc.createElement('strong'), { display: 'block', marginBottom: '4px' });
    title.textContent = 'Controls';
    // Two columns, so a description that wraps stays in its own column.
    const table = style(doc.createElement('div'), { display: 'grid', gridTemplateColumns: 'auto 1fr', columnGap: '12px' });
    for (const [k, what] of CONTROLS_HELP) {
      const key = style(doc.createElement('span'), { fontWeight: '600', whiteSpace: 'nowrap' });
      key.textContent = k;
      const text = doc.createElement('span');
      text.textContent = what;
      table.append(key, text);
    }
    this.help.append(title, table);
    host.append(this.root, this.help);
  }

  update(d: HudData): void {
    const deg = ((((-d.headingRad * 180) / Math.PI) % 360) + 360) % 360; // compass: clockwise from −z
    const text =
      `${(Math.abs(d.speedMps) * MPS_TO_KNOTS).toFixed(1).padStart(5)} kn  ${d.speedMps.toFixed(1).padStart(5)} m/s\n` +
      `throttle ${Math.round(d.throttle * 100).toString().padStart(4)}%\n` +
      `heading  ${Math.round(deg).toString().padStart(3, '0')}°\n` +
      `camera   ${d.camera === 'first' ? 'first person' : 'chase'}\n` +
      `${d.fps > 0 ? d.fps.toFixed(0) : '–'} fps`;
    if (text !== this.lastText) {
      this.lines.textContent = text;
      this.lastText = text;
    }
  }

  toggleHelp(): void {
    this.help.hidden = !this.help.hidden;
    if (this.help.hidden) return;
    // Beside the read-out where there is room, else under it (a phone held upright): one
    // layout read when the help opens, none per frame.
    this.help.style.top = '10px';
    const readout = this.root.getBoundingClientRect();
    if (this.help.getBoundingClientRect().left < readout.right + 8) {
      this.help.style.top = `${this.root.offsetTop + this.root.offsetHeight + 8}px`;
    }
  }

  dispose(): void {
    this.root.remove();
    this.help.remove();
  }
}
