import { chromium } from '@playwright/test';
const url = process.argv[2]; const out = process.argv[3] || '/tmp/shot.png';
const w = +(process.argv[4]||640), h = +(process.argv[5]||360);
const b = await chromium.launch({ executablePath: '/usr/bin/chromium', args: ['--use-angle=swiftshader','--enable-unsafe-swiftshader','--no-sandbox','--disable-background-networking','--disable-component-update','--disable-sync','--no-first-run'] });
const p = await b.newPage({ viewport: { width: w, height: h } });
p.on('console', m => console.log('console', m.type(), m.text()));
p.on('pageerror', e => console.log('pageerror', e.message));
await p.goto(url);
await p.waitForFunction(() => document.documentElement.dataset.state !== 'loading', null, { timeout: 120000 });
if (process.argv[6]) { const r = await p.evaluate(process.argv[6]); console.log('eval:', JSON.stringify(r)?.slice(0, 2000)); }
await p.screenshot({ path: out });
console.log('state', await p.evaluate(() => document.documentElement.dataset.state));
await b.close();
