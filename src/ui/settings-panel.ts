import { HUD_AVOID_CLASS } from './hud.ts';

/**
 * The page's settings panel (the page's, not the library's: src/main.ts makes it): wind speed
 * and direction, the waves' physics, quality, camera and sound, opened by its button (top
 * right, beside a mute button) or the O key, closed by either, Esc or its × button. DOM only,
 * styled by src/page.css; it says what changed through `onChange` and the page applies it. Closed,
 * it takes no keys but O: the canvas keeps them.
 *
 *     const panel = new SettingsPanel(host, settings, (key, all) => apply(key, all), focusCanvas);
 *     panel.show('camera', 'first');   // a change made elsewhere (the C key)
 */
export interface PageSettings {
  wind: number;
  windFromDeg: number;
  waves: 'dispersive' | 'springs';
  quality: 'auto' | 'low' | 'medium' | 'high';
  camera: 'first' | 'chase';
  sound: 'on' | 'off';
}

/** The key that opens and closes the panel (KeyboardEvent.code). */
export const SETTINGS_KEY = 'KeyO';

const COMPASS = ['N', 'NE', 'E', 'SE', 'S', 'SW', 'W', 'NW'];
const SVG = 'http://www.w3.org/2000/svg';

function compass(deg: number): string {
  return COMPASS[Math.round(deg / 45) % 8]!;
}

function icon(doc: Document, paths: string[]): SVGSVGElement {
  const svg = doc.createElementNS(SVG, 'svg');
  svg.setAttribute('viewBox', '0 0 24 24');
  svg.setAttribute('aria-hidden', 'true');
  for (const d of paths) {
    const p = doc.createElementNS(SVG, 'path');
    p.setAttribute('d', d);
    svg.append(p);
  }
  return svg;
}

/** Three sliders (settings), and a speaker with and without its waves (sound on, off). */
const SLIDERS = ['M4 6h16M4 12h16M4 18h16', 'M9 4v4M15 10v4M7 16v4'];
const SPEAKER = 'M4 9h4l5-4v14l-5-4H4z';
const SPEAKER_ON = [SPEAKER, 'M16 9a4 4 0 0 1 0 6M18.5 6.5a7.5 7.5 0 0 1 0 11'];
const SPEAKER_OFF = [SPEAKER, 'M16 9l5 6M21 9l-5 6'];

export class SettingsPanel {
  readonly buttons: HTMLElement;
  readonly panel: HTMLElement;
  private readonly settings: PageSettings;
  private readonly onChange: (key: keyof PageSettings, all: Readonly<PageSettings>) => void;
  private readonly returnFocus: () => void;
  private readonly toggleButton: HTMLButtonElement;
  private readonly muteButton: HTMLButtonElement;
  private readonly fields = new Map<keyof PageSettings, HTMLInputElement | HTMLSelectElement>();
  private readonly labels = new Map<keyof PageSettings, HTMLElement>();
  private readonly off: (() => void)[] = [];
  private readonly host: HTMLElement;
  private observer: MutationObserver | null = null;

  constructor(host: HTMLElement, settings: PageSettings, onChange: (key: keyof PageSettings, all: Readonly<PageSettings>) => void, returnFocus: () => void) {
    this.host = host;
    this.settings = { ...settings };
    this.onChange = onChange;
    this.returnFocus = returnFocus;
    const doc = host.ownerDocument;
    const el = <K extends keyof HTMLElementTagNameMap>(tag: K, cls: string, text?: string): HTMLElementTagNameMap[K] => {
      const e = doc.createElement(tag);
      e.className = cls;
      if (text !== undefined) e.textContent = text;
      return e;
    };
    const listen = (t: EventTarget, type: string, fn: (e: Event) => void) => {
      t.addEventListener(type, fn);
      this.off.push(() => t.removeEventListener(type, fn));
    };

    this.buttons = el('div', `wf-page-buttons ${HUD_AVOID_CLASS}`);
    this.muteButton = el('button', 'wf-page-button wf-mute');
    this.toggleButton = el('button', 'wf-page-button wf-settings-button');
    this.toggleButton.append(icon(doc, SLIDERS));
    this.toggleButton.title = 'Settings (O)';
    this.toggleButton.setAttribute('aria-label', 'Settings');
    this.toggleButton.setAttribute('aria-expanded', 'false');
    for (const b of [this.muteButton, this.toggleButton]) b.type = 'button';
    this.buttons.append(this.muteButton, this.toggleButton);
    listen(this.muteButton, 'click', () => this.set('sound', this.settings.sound === 'on' ? 'off' : 'on'));
    listen(this.toggleButton, 'click', () => this.toggle());

    this.panel = el('div', 'wf-settings');
    this.panel.id = 'wf-settings';
    this.panel.hidden = true;
    this.panel.setAttribute('role', 'dialog');
    this.panel.setAttribute('aria-label', 'Settings');
    this.toggleButton.setAttribute('aria-controls', this.panel.id);
    const head = el('div', 'wf-settings-head');
    const title = el('strong', '', 'Settings');
    const close = el('button', 'wf-settings-close', '×');
    close.type = 'button';
    close.setAttribute('aria-label', 'Close the settings');
    listen(close, 'click', () => this.close());
    head.append(title, close);
    this.panel.append(head);

    const row = (key: keyof PageSettings, name: string, control: HTMLElement) => {
      const r = el('label', `wf-settings-row wf-setting-${key}`);
      const top = el('span', 'wf-settings-label');
      const value = el('span', 'wf-settings-value');
      top.append(el('span', '', name), value);
      this.labels.set(key, value);
      r.append(top, control);
      this.panel.append(r);
    };
    const slider = (key: 'wind' | 'windFromDeg', name: string, min: number, max: number, step: number) => {
      const box = el('span', 'wf-settings-slider');
      const input = el('input', '');
      Object.assign(input, { type: 'range', min: String(min), max: String(max), step: String(step) });
      input.setAttribute('aria-label', name);
      const nudge = (sign: number, label: string) => {
        const b = el('button', `wf-settings-nudge wf-${sign < 0 ? 'less' : 'more'}`, sign < 0 ? '−' : '+');
        b.type = 'button';
        b.setAttribute('aria-label', `${name}: ${label}`);
        listen(b, 'click', (e) => {
          // A button inside a label would also click the label's control.
          e.preventDefault();
          const v = Math.min(max, Math.max(min, this.settings[key] + sign * step));
          if (v !== this.settings[key]) this.set(key, v);
        });
        return b;
      };
      listen(input, 'input', () => this.set(key, Number(input.value)));
      box.append(nudge(-1, 'less'), input, nudge(1, 'more'));
      this.fields.set(key, input);
      row(key, name, box);
    };
    const choice = (key: 'waves' | 'quality' | 'camera', name: string, options: [string, string][]) => {
      const select = el('select', '');
      for (const [value, text] of options) {
        const o = el('option', '', text);
        o.value = value;
        select.append(o);
      }
      listen(select, 'change', () => this.set(key, select.value as never));
      this.fields.set(key, select);
      row(key, name, select);
    };
    slider('wind', 'Wind', 0, 25, 1);
    slider('windFromDeg', 'Wind from', 0, 360, 15);
    choice('waves', 'Waves', [['dispersive', 'deep water (Kelvin wake)'], ['springs', 'spring membrane']]);
    choice('quality', 'Quality', [['auto', 'auto'], ['low', 'low'], ['medium', 'medium'], ['high', 'high']]);
    choice('camera', 'Camera', [['chase', 'chase'], ['first', 'first person (helm)']]);
    const sound = el('input', '');
    sound.type = 'checkbox';
    listen(sound, 'change', () => this.set('sound', sound.checked ? 'on' : 'off'));
    this.fields.set('sound', sound);
    row('sound', 'Sound', sound);
    for (const key of Object.keys(this.settings) as (keyof PageSettings)[]) this.reflect(key);

    listen(doc, 'keydown', (e) => this.key(e as KeyboardEvent));
    host.append(this.buttons, this.panel);
    // The touch controls' buttons take the top right corner when they come: sit under them.
    const place = () => this.buttons.classList.toggle('wf-below-touch', !!host.querySelector('.wf-touch-buttons'));
    if (typeof MutationObserver === 'function') {
      this.observer = new MutationObserver(place);
      this.observer.observe(host, { childList: true });
    }
    place();
  }

  get isOpen(): boolean {
    return !this.panel.hidden;
  }

  open(): void {
    if (this.isOpen) return;
    this.panel.hidden = false;
    this.toggleButton.setAttribute('aria-expanded', 'true');
    // The keys now work the panel's controls (the canvas's blur releases what the boat held).
    this.fields.get('wind')?.focus({ preventScroll: true });
  }

  close(): void {
    if (!this.isOpen) return;
    const inside = this.panel.contains(this.host.ownerDocument.activeElement);
    this.panel.hidden = true;
    this.toggleButton.setAttribute('aria-expanded', 'false');
    if (inside || this.host.ownerDocument.activeElement === this.toggleButton) this.returnFocus();
  }

  toggle(): void {
    if (this.isOpen) this.close();
    else this.open();
  }

  /** Shows a value changed elsewhere (the C key's camera), without calling onChange. */
  show<K extends keyof PageSettings>(key: K, value: PageSettings[K]): void {
    if (this.settings[key] === value) return;
    this.settings[key] = value;
    this.reflect(key);
  }

  private set<K extends keyof PageSettings>(key: K, value: PageSettings[K]): void {
    if (this.settings[key] === value) return;
    this.settings[key] = value;
    this.reflect(key);
    this.onChange(key, this.settings);
  }

  private reflect(key: keyof PageSettings): void {
    const s = this.settings;
    const field = this.fields.get(key);
    if (field instanceof HTMLInputElement && field.type === 'checkbox') field.checked = s.sound === 'on';
    else if (field && field.value !== String(s[key])) field.value = String(s[key]);
    const label = this.labels.get(key);
    if (key === 'wind' && label) label.textContent = s.wind === 0 ? 'calm' : `${s.wind} m/s`;
    if (key === 'windFromDeg' && label) label.textContent = `${s.windFromDeg}° ${compass(s.windFromDeg)}`;
    if (key === 'sound') {
      const on = s.sound === 'on';
      if (label) label.textContent = on ? 'on' : 'off';
      this.muteButton.replaceChildren(icon(this.host.ownerDocument, on ? SPEAKER_ON : SPEAKER_OFF));
      this.muteButton.setAttribute('aria-label', on ? 'Mute' : 'Sound on');
      this.muteButton.title = on ? 'Mute' : 'Sound on';
      this.muteButton.setAttribute('aria-pressed', on ? 'false' : 'true');
    }
  }

  private key(e: KeyboardEvent): void {
    if (e.code === 'Escape' && this.isOpen) {
      this.close();
      return;
    }
    if (e.code !== SETTINGS_KEY || e.repeat || e.ctrlKey || e.metaKey || e.altKey) return;
    const t = e.target as HTMLElement | null;
    // Typing in a text field of a host page is not a command.
    if (t && (t.isContentEditable || (t instanceof HTMLInputElement && t.type === 'text') || t instanceof HTMLTextAreaElement)) return;
    e.preventDefault();
    this.toggle();
  }

  dispose(): void {
    for (const f of this.off) f();
    this.off.length = 0;
    this.observer?.disconnect();
    this.buttons.remove();
    this.panel.remove();
  }
}
