import { test as base, expect, type Page } from '@playwright/test';

/**
 * Browser tests fail on any console error, page error or GL error. `open()` loads index.html
 * with options as URL parameters and waits for `ready` (or for the error panel).
 */
type Fixtures = {
  problems: string[];
  open: (params?: Record<string, string | number | boolean>, path?: string) => Promise<void>;
};

export const test = base.extend<Fixtures>({
  problems: async ({ page }, use) => {
    const problems: string[] = [];
    page.on('console', (m) => {
      if (m.type() === 'error') problems.push(`console.error: ${m.text()}`);
    });
    page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
    await use(problems);
  },
  open: async ({ page, problems }, use) => {
    void problems;
    await use(async (params = {}, path = 'index.html') => {
      const q = new URLSearchParams(Object.entries(params).map(([k, v]) => [k, String(v)]));
      await page.goto(`${path}${q.size ? `?${q}` : ''}`);
      await page.waitForFunction(() => document.documentElement.dataset.state !== 'loading', null, { timeout: 60_000 });
    });
  },
});

test.afterEach(async ({ page, problems }) => {
  // The page's own context: getContext returns the same one the app made, so getError sees
  // whatever the app left behind.
  const glError = await page
    .evaluate(() => {
      const c = document.querySelector('canvas');
      const gl = c?.getContext('webgl2');
      // A context the test left lost on purpose reports CONTEXT_LOST_WEBGL, which is no fault.
      return gl && !gl.isContextLost() ? gl.getError() : 0;
    })
    .catch(() => 0);
  expect(problems, 'console or page errors').toEqual([]);
  expect(glError, 'gl.getError() after the test').toBe(0);
});

export async function expectReady(page: Page): Promise<void> {
  const state = await page.evaluate(() => document.documentElement.dataset.state);
  if (state !== 'ready') {
    const text = await page.locator('.wf-error').textContent().catch(() => null);
    throw new Error(`page state is ${state}: ${text ?? '(no error panel)'}`);
  }
}

export { expect };
