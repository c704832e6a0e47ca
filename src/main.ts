// The page entry: options from the URL, one Wakefield on the page's canvas, window.wakefield
// for tests and the console, and the settings panel (src/ui/settings-panel.ts), whose changes
// are written back to the URL (history replace: the address shares the view). Every failure
// ends in the error panel, in words; passing trouble (a lost graphics context) in a notice.
import { createWakefield, TIME_RANGE, type Wakefield } from './app.ts';
import { parseTextOptions } from './options.ts';
import type { WakefieldOptions } from './types.ts';
import { showError } from './ui/error-panel.ts';
import { addHelpRow } from './ui/hud.ts';
import { showNotice } from './ui/notice.ts';
import { SettingsPanel, type PageSettings } from './ui/settings-panel.ts';

declare global {
  interface Window {
    wakefield?: Wakefield;
    wakefieldError?: unknown;
  }
}

/** Settings that need a new instance (the wind sea, the wave physics and the sim are built once). */
const REBUILT: readonly (keyof PageSettings)[] = ['wind', 'windFromDeg', 'waves', 'quality'];
/** A slider dragged or a button pressed several times in a row rebuilds once, this long after. */
const REBUILD_DELAY_MS = 350;
/** How often the page looks whether the camera changed by its key (C), for the URL. */
const CAMERA_CHECK_MS = 400;

let canvas = document.querySelector<HTMLCanvasElement>('#wakefield');
const root = document.querySelector<HTMLElement>('#app') ?? document.body;
const params = new URLSearchParams(location.search);
let wf: Wakefield | null = null;
let rebuildTimer = 0;

function report(e: unknown): void {
  window.wakefieldError = e;
  showError(root, e);
  document.documentElement.dataset.state = 'error';
}

/** The URL's options; the page plays sound unless told not to, or under the manual clock. */
function pageOptions(): WakefieldOptions {
  const given = parseTextOptions(params.entries());
  return { ...given, sound: given.sound ?? (given.clock === 'manual' ? 'off' : 'on') };
}

function mount(target: HTMLCanvasElement, options: WakefieldOptions): Wakefield {
  document.documentElement.dataset.state = 'loading';
  const made = createWakefield(target, options);
  window.wakefield = made;
  made.onError(report);
  made.onNotice((m) => showNotice(root, m));
  made.ready.then(
    () => {
      if (wf === made) document.documentElement.dataset.state = 'ready';
    },
    (e) => report(e),
  );
  return made;
}

/**
 * A new instance with the URL's options, on a new canvas in the old one's place (the old
 * context is given back at once), carrying over the boat, the camera and the wake (the wake
 * only at the same sim size), as `<wake-field>` does when an attribute changes.
 */
function rebuild(): void {
  rebuildTimer = 0;
  const before = wf;
  if (!before || !canvas) return;
  const boat = before.boat;
  const camera = before.camera;
  const timeS = before.timeS;
  const sound = before.sound.on;
  let water = null;
  try {
    water = before.readWater();
  } catch {
    // A lost context has no copy to give: the wake starts calm.
  }
  const hadFocus = document.activeElement === canvas;
  before.destroy();
  const fresh = canvas.cloneNode(false) as HTMLCanvasElement;
  canvas.replaceWith(fresh);
  canvas = fresh;
  root.querySelector('.wf-error')?.remove();
  try {
    wf = mount(fresh, { ...pageOptions(), sound: sound ? 'on' : 'off' });
  } catch (e) {
    wf = null;
    report(e);
    return;
  }
  wf.setBoat(boat);
  wf.setCamera(camera);
  // The same wind sea on: its clock goes on from where it was (within TIME_RANGE).
  wf.setTime(Math.min(timeS, TIME_RANGE.max));
  try {
    if (water) wf.writeWater(water);
  } catch {
    // Water of another size (the quality changed): the new water starts calm.
  }
  if (hadFocus) fresh.focus({ preventScroll: true });
  helpRows();
}

function helpRows(): void {
  // Only where there is a panel to open (the HUD's help, hud=true).
  if (panel) addHelpRow(root, 'O', 'settings: wind, waves, quality, camera, sound');
}

function writeUrl(key: string, value: string): void {
  params.set(key, value);
  history.replaceState(history.state, '', `${location.pathname}?${params}${location.hash}`);
}

function changed(key: keyof PageSettings, s: Readonly<PageSettings>): void {
  writeUrl(key, String(s[key]));
  if (!wf) return;
  if (key === 'camera') wf.setCamera({ mode: s.camera });
  else if (key === 'sound') wf.sound.on = s.sound === 'on';
  else if (REBUILT.includes(key)) {
    clearTimeout(rebuildTimer);
    rebuildTimer = window.setTimeout(rebuild, REBUILD_DELAY_MS);
  }
}

let panel: SettingsPanel | null = null;
try {
  if (!canvas) throw new Error('index.html has no <canvas id="wakefield">.');
  const options = pageOptions();
  wf = mount(canvas, options);
  const o = wf.options;
  if (o.hud) {
    const settings: PageSettings = { wind: o.wind, windFromDeg: o.windFromDeg, waves: o.waves, quality: options.quality ?? 'auto', camera: o.camera, sound: o.sound };
    panel = new SettingsPanel(root, settings, changed, () => canvas?.focus({ preventScroll: true }));
    helpRows();
  }
  // The C key (or a pad's button) changes the camera: the panel and the URL follow.
  window.setInterval(() => {
    const mode = wf?.camera.mode;
    if (!mode || mode === (params.get('camera') ?? o.camera)) return;
    writeUrl('camera', mode);
    panel?.show('camera', mode);
  }, CAMERA_CHECK_MS);
  // The page is the app: its canvas takes the keys from the start.
  canvas.focus({ preventScroll: true });
} catch (e) {
  report(e);
}
