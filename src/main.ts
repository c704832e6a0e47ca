// The page entry: options from the URL, one Wakefield on the page's canvas, window.wakefield
// for tests and the console. Every failure ends in the error panel, in words; passing trouble
// (a lost graphics context) in a notice.
import { createWakefield, type Wakefield } from './app.ts';
import { parseTextOptions } from './options.ts';
import { showError } from './ui/error-panel.ts';
import { showNotice } from './ui/notice.ts';

declare global {
  interface Window {
    wakefield?: Wakefield;
    wakefieldError?: unknown;
  }
}

const canvas = document.querySelector<HTMLCanvasElement>('#wakefield');
const root = document.querySelector<HTMLElement>('#app') ?? document.body;

function report(e: unknown): void {
  window.wakefieldError = e;
  showError(root, e);
  document.documentElement.dataset.state = 'error';
}

try {
  if (!canvas) throw new Error('index.html has no <canvas id="wakefield">.');
  const options = parseTextOptions(new URLSearchParams(location.search).entries());
  const wf = createWakefield(canvas, options);
  window.wakefield = wf;
  // The page is the app: its canvas takes the keys from the start.
  canvas.focus({ preventScroll: true });
  wf.onError(report);
  wf.onNotice((m) => showNotice(root, m));
  wf.ready.then(
    () => (document.documentElement.dataset.state = 'ready'),
    (e) => report(e),
  );
} catch (e) {
  report(e);
}
