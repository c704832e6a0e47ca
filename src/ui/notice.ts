/**
 * A one-line notice over the canvas (context lost, wake reset): shown in words, cleared with
 * null. `role="status"` so assistive technology reads it out. Styled through the CSSOM, so it
 * looks the same in the page, in a shadow root and under a strict CSP.
 */
export function showNotice(host: HTMLElement | ShadowRoot, message: string | null): void {
  let el = host.querySelector<HTMLElement>('.wf-notice');
  if (!message) {
    el?.remove();
    return;
  }
  if (!el) {
    el = (host.ownerDocument ?? document).createElement('div');
    el.className = 'wf-notice';
    el.setAttribute('role', 'status');
    Object.assign(el.style, {
      position: 'absolute', left: '50%', bottom: '12px', transform: 'translateX(-50%)', zIndex: '5',
      padding: '6px 12px', borderRadius: '6px', background: 'rgba(10, 20, 35, 0.85)', color: '#f4f6f8',
      width: 'max-content', maxWidth: '90%', boxSizing: 'border-box', textAlign: 'center', font: '14px/1.4 system-ui, sans-serif',
    });
    host.appendChild(el);
  }
  el.textContent = message;
}
