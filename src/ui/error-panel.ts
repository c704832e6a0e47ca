import { WakefieldError } from '../errors.ts';

/** Words for the user from any error: typed errors carry their own sentence. */
export function describeError(e: unknown): { title: string; detail: string } {
  if (e instanceof WakefieldError) {
    const titles: Record<string, string> = {
      unsupported: 'Your browser cannot show Wakefield',
      option: 'A setting is not valid',
      obj: 'The boat model could not be read',
      load: 'Something could not be loaded',
      shader: 'A shader failed to build',
      framebuffer: 'A render target could not be made',
      simulation: 'The water simulation settings are not valid',
      contextlost: 'The graphics context was lost',
    };
    return { title: titles[e.kind] ?? 'Wakefield stopped', detail: e.message };
  }
  if (e instanceof Error) return { title: 'Wakefield stopped', detail: e.message };
  return { title: 'Wakefield stopped', detail: String(e) };
}

/**
 * Shows an error in words inside `host` (the page or an element's shadow root): never a blank
 * canvas. Idempotent; returns the panel element.
 */
export function showError(host: HTMLElement | ShadowRoot, e: unknown): HTMLElement {
  const doc = host.ownerDocument ?? document;
  let panel = host.querySelector<HTMLElement>('.wf-error');
  if (!panel) {
    panel = doc.createElement('div');
    panel.className = 'wf-error';
    panel.setAttribute('role', 'alert');
    // Styled through the CSSOM, so it looks the same in a shadow root and under a strict CSP.
    Object.assign(panel.style, {
      position: 'absolute', left: '50%', top: '50%', transform: 'translate(-50%, -50%)', zIndex: '10',
      width: 'max-content', maxWidth: 'min(90%, 46rem)', boxSizing: 'border-box', padding: '1rem 1.25rem',
      borderRadius: '8px', background: 'rgba(20, 28, 40, 0.92)', color: '#f4f6f8',
      boxShadow: '0 8px 30px rgba(0, 0, 0, 0.35)', font: '14px/1.4 system-ui, sans-serif',
    });
    host.appendChild(panel);
  }
  const { title, detail } = describeError(e);
  panel.replaceChildren();
  const h = doc.createElement('strong');
  Object.assign(h.style, { display: 'block', fontSize: '1.1rem', marginBottom: '0.5rem' });
  h.textContent = title;
  const pre = doc.createElement('pre');
  Object.assign(pre.style, { margin: '0', whiteSpace: 'pre-wrap', wordBreak: 'break-word', font: '12px/1.45 ui-monospace, Menlo, Consolas, monospace' });
  pre.textContent = detail;
  panel.append(h, pre);
  panel.hidden = false;
  return panel;
}
