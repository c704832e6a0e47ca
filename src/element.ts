import { createWakefield, TIME_RANGE, type Wakefield } from './app.ts';
import type { WakefieldOptions, WaterSnapshot } from './types.ts';
import { OPTION_NAMES, parseTextOptions } from './options.ts';
import { showError } from './ui/error-panel.ts';
import { showNotice } from './ui/notice.ts';

/**
 * `<wake-field>`: Wakefield as an element, in the habits of `<model-viewer>`. Attributes are the
 * options; it fills its box; its canvas lives in an open shadow root (host CSS neither leaks in
 * nor out); `element.wakefield` is its instance once connected; it fires `load` when ready and
 * `error` (a CustomEvent whose detail is the error) when something fails. Changing an attribute
 * rebuilds the instance with the new options (the boat's, the camera's, the clock's and, at the
 * same sim size, the water's state carry over), or, if the value is invalid, is refused with an error
 * while the running instance stays. After a failure, fixing an attribute builds it again.
 */
export class WakeFieldElement extends HTMLElement {
  static get observedAttributes(): string[] {
    return OPTION_NAMES.map((n) => n.toLowerCase());
  }

  /** The running instance, or null before connection, after removal, or after a failure. */
  wakefield: Wakefield | null = null;
  private readonly root: ShadowRoot;
  private readonly frame: HTMLDivElement;
  private canvas: HTMLCanvasElement | null = null;
  private rebuildQueued = false;

  constructor() {
    super();
    // delegatesFocus: focusing the element (click, tab, element.focus()) focuses its canvas,
    // which is where the keys are read.
    this.root = this.attachShadow({ mode: 'open', delegatesFocus: true });
    // CSSOM only: works under a Content Security Policy without 'unsafe-inline' styles.
    this.frame = this.ownerDocument.createElement('div');
    Object.assign(this.frame.style, { position: 'relative', width: '100%', height: '100%', overflow: 'hidden', background: '#8fb3d6', color: '#fff', font: '14px/1.4 system-ui, sans-serif' });
    this.root.append(this.frame);
  }

  connectedCallback(): void {
    // A custom element is inline by default; make it fill the box the host gives it.
    if (!this.style.display) this.style.display = 'block';
    if (!this.style.position) this.style.position = 'relative';
    if (!this.style.minHeight) this.style.minHeight = '150px';
    this.build();
  }

  disconnectedCallback(): void {
    this.teardown();
  }

  attributeChangedCallback(_name: string, oldValue: string | null, newValue: string | null): void {
    // Also after a failure (no instance): fixing the attribute that failed builds it again.
    if (oldValue === newValue || !this.isConnected) return;
    // Several attributes set in one task rebuild once.
    if (this.rebuildQueued) return;
    this.rebuildQueued = true;
    queueMicrotask(() => {
      // A build since (connectedCallback after an upgrade's attribute callbacks) already read
      // every attribute: building again would fetch the model and make a context twice.
      if (!this.rebuildQueued || !this.isConnected) return;
      this.rebuildQueued = false;
      let options: WakefieldOptions;
      try {
        options = this.readOptions();
      } catch (e) {
        // Refused: the running instance stays as it was.
        this.report(e, false);
        return;
      }
      this.build(options);
    });
  }

  private readOptions(): WakefieldOptions {
    const entries: [string, string][] = [];
    for (const a of Array.from(this.attributes)) {
      if (WakeFieldElement.observedAttributes.includes(a.name)) entries.push([a.name, a.value]);
    }
    return parseTextOptions(entries);
  }

  private build(options?: WakefieldOptions): void {
    this.rebuildQueued = false;
    const before = this.wakefield;
    const boat = before?.boat;
    const camera = before?.camera;
    // The clock carries over too, except into the manual clock from the real-time one: what a
    // manual instance draws then depends only on the calls made to it (its clock starts at 0).
    const timeS = before?.timeS;
    const fromRealtime = before?.options.clock === 'realtime';
    // The wake carries over too. A lost context gives its last copy; with none yet, calm water.
    let water: WaterSnapshot | null = null;
    try {
      if (before) water = before.readWater();
    } catch {
      // No copy to carry.
    }
    this.teardown();
    this.frame.querySelector('.wf-error')?.remove();
    const doc = this.ownerDocument;
    const canvas = doc.createElement('canvas');
    Object.assign(canvas.style, { display: 'block', width: '100%', height: '100%', outline: 'none', touchAction: 'none' });
    canvas.tabIndex = 0;
    this.frame.prepend(canvas);
    this.canvas = canvas;
    let wf: Wakefield;
    try {
      wf = createWakefield(canvas, options ?? this.readOptions());
    } catch (e) {
      this.report(e, true);
      return;
    }
    this.wakefield = wf;
    if (boat) wf.setBoat(boat);
    if (camera) wf.setCamera(camera);
    if (timeS !== undefined && !(fromRealtime && wf.options.clock === 'manual')) wf.setTime(Math.min(timeS, TIME_RANGE.max));
    try {
      if (water) wf.writeWater(water);
    } catch {
      // writeWater refuses water of another size (quality or simSize changed) or water that
      // diverged to a non-finite value: the new water starts calm.
    }
    wf.onError((e) => this.report(e, true));
    wf.onNotice((m) => showNotice(this.frame, m));
    wf.ready.then(
      () => {
        if (this.wakefield === wf) this.dispatchEvent(new Event('load'));
      },
      () => undefined, // reported through onError
    );
  }

  private report(e: unknown, fatal: boolean): void {
    if (fatal) this.teardown(true);
    showError(this.frame, e);
    this.dispatchEvent(new CustomEvent('error', { detail: e }));
  }

  private teardown(keepCanvas = false): void {
    // destroy() tells the notice listener to clear a notice still showing.
    this.wakefield?.destroy();
    this.wakefield = null;
    if (!keepCanvas) {
      this.canvas?.remove();
      this.canvas = null;
    }
  }
}

/** Defines `<wake-field>` once (a second copy of the library on the page reuses the first). */
export function defineWakeField(name = 'wake-field'): void {
  if (typeof customElements !== 'undefined' && !customElements.get(name)) customElements.define(name, WakeFieldElement);
}
