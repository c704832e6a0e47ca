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
    host.appendChild(panel);
  }
  const { title, detail } = describeError(e);
  panel.replaceChildren();
  const h = doc.createElement('strong');
  h.textContent = title;
  const pre = doc.createElement('pre');
  pre.textContent = detail;
  panel.append(h, pre);
  panel.hidden = false;
  return panel;
}
