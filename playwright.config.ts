import { defineConfig } from '@playwright/test';

// Two tiers (docs/conventions.md, 15): tests/unit runs in Node without a browser; tests/browser drives the
// built page in headless Chromium rendering WebGL2 through ANGLE + SwiftShader, which is
// deterministic, so screenshots are compared against committed baselines.
const chromiumArgs = [
  '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader',
  '--no-sandbox',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
];

// WAKEFIELD_TEST_PORT lets several checkouts (git worktrees) test side by side, each against its
// own build: reuseExistingServer would otherwise hand one checkout's tests another's server.
const port = Number(process.env.WAKEFIELD_TEST_PORT || 4173);

/** Browser files of under a minute of worker time, run after the long ones. */
const QUICK_BROWSER_FILES = ['**/play.spec.ts', '**/fixtures.spec.ts', '**/package.spec.ts', '**/docs-example.spec.ts', '**/fused-fallback.spec.ts', '**/gl.spec.ts'];

const BROWSER_USE = {
  baseURL: `http://127.0.0.1:${port}/`,
  browserName: 'chromium',
  viewport: { width: 320, height: 240 },
  deviceScaleFactor: 1,
  launchOptions: {
    executablePath: process.env.CHROMIUM_PATH || '/usr/bin/chromium',
    args: chromiumArgs,
  },
} as const;

export default defineConfig({
  testDir: 'tests',
  timeout: 120_000,
  expect: {
    timeout: 30_000,
    // SwiftShader gives the same pixels run after run; the tolerance only absorbs differences
    // between machines of this kind (another CPU's float rounding in a few pixels).
    toHaveScreenshot: { maxDiffPixelRatio: 0.002, threshold: 0.1, animations: 'disabled' },
  },
  snapshotPathTemplate: '{testDir}/baselines/{testFileName}/{arg}{ext}',
  fullyParallel: false,
  // Two workers, CI too: the Node physics files and the browser files share the two cores (a
  // software-rendered page leaves a core idle much of the time). No test depends on the machine
  // being idle: the real-time tests run the page on a virtual clock.
  workers: 2,
  retries: 0,
  reporter: [['list'], ['./tests/summary-reporter.ts']],
  webServer: {
    command: `npx vite preview --host 127.0.0.1 --port ${port} --strictPort`,
    url: `http://127.0.0.1:${port}/index.html`,
    reuseExistingServer: !process.env.CI,
    timeout: 60_000,
  },
  // The two workers take files in order, project by project: the long files first (the Node
  // physics, then the browser files of a minute or more), so the run does not end with one
  // worker idle while the other finishes a long file.
  projects: [
    { name: 'unit', testDir: 'tests/unit' },
    {
      name: 'browser',
      testDir: 'tests/browser',
      testIgnore: QUICK_BROWSER_FILES,
      use: BROWSER_USE,
    },
    {
      name: 'browser-quick',
      testDir: 'tests/browser',
      testMatch: QUICK_BROWSER_FILES,
      use: BROWSER_USE,
    },
  ],
});
