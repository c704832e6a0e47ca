import type { Page } from '@playwright/test';
import { calmWater, drawnPixels, type DrawnPixels } from './fixtures.ts';
import { createView, updateView } from '../../src/world/camera.ts';

/**
 * How much the simulated wake changes the picture: the frame as drawn, then the same frame with
 * the wake taken out, and the spread (standard deviation, in 8-bit grey levels) of their
 * luminance difference over the pixels whose sea lies in a region of the boat's frame. Each
 * pixel's world place comes from two more pages run with the same calls under
 * debug=surface-xz and debug=surface-y (README, options), with a small sim (below). Those give
 * x and z modulo 256 m; which
 * 256 m is the one nearest where the pixel's ray meets the still water, from the page's own
 * camera code (its error, from the waves and the boat's ride, is metres, not 128).
 *
 * The wake is taken out by one of two ways:
 * - 'clear': writeWater of calm water at the same instant (the fine simulation's part);
 * - 'rest': a page whose boat stayed at rest for the same time and was then put where the
 *   moving one ended (for the part of the wake that lies beyond the fine simulation). Its boat
 *   rides other water, so its camera sits a few centimetres otherwise: under a wind sea that
 *   alone moves every pixel of the sea (about 4 grey levels 150–240 m behind at wind 5);
 * - 'far': writeWater of the page's own copy at the same instant, which keeps the fine water
 *   and starts the far field calm (the far part of the wake, with the camera exactly as it was).
 */

type Open = (params?: Record<string, string | number | boolean>) => Promise<void>;

/** Cells a side of the placing pages' sim (README, options: 32 … 2048). */
const PLACING_SIM_SIZE = 64;

export interface ContrastCase {
  wind: number;
  /** Steps at `throttle` from rest, straight ahead. */
  steps: number;
  throttle: number;
  camera: { mode: 'chase' | 'first'; yawRad: number; pitchRad: number; distanceM?: number };
  /** The region: metres behind the bow's position (along the track) and across it. */
  behindM: [number, number];
  minAcrossM: number;
  /** Half-angle of the wedge from the boat (°). */
  wedgeDeg: number;
  reference: 'clear' | 'rest' | 'far';
  quality?: string;
}

export interface ContrastResult {
  /** Standard deviation of the luminance difference (grey levels). */
  spread: number;
  /** Its 5–95 % range. */
  range90: number;
  pixels: number;
  /** The two pictures' luminance spreads in the region (for the notes). */
  spreadWith: number;
  spreadWithout: number;
  /** The spread by distance: each 10 m of the region from its near end (metres behind, pixels, spread). */
  byDistance: { fromM: number; pixels: number; spread: number }[];
}


/** Runs the drive; returns the boat at its end. */
async function drive(page: Page, c: ContrastCase, atRest: boolean): Promise<{ x: number; z: number; headingRad: number; speedMps: number }> {
  return page.evaluate(([c, atRest]) => {
    const wf = window.wakefield!;
    if (atRest) {
      wf.step(c.steps);
      return wf.boat;
    }
    wf.setBoat({ throttle: c.throttle });
    wf.step(c.steps);
    wf.setCamera(c.camera as never);
    wf.step(0);
    return wf.boat;
  }, [c, atRest] as const);
}

/** Puts the resting page's boat where the moving one ended, with its speed, and the camera. */
async function place(page: Page, c: ContrastCase, b: { x: number; z: number; headingRad: number; speedMps: number }): Promise<void> {
  await page.evaluate(([c, b]) => {
    const wf = window.wakefield!;
    wf.setBoat({ x: b.x, z: b.z, headingRad: b.headingRad, speedMps: b.speedMps, throttle: c.throttle });
    wf.setCamera(c.camera as never);
    wf.step(0);
  }, [c, b] as const);
}

const lum = (d: number[], k: number): number => 0.2126 * d[k]! + 0.7152 * d[k + 1]! + 0.0722 * d[k + 2]!;

function std(v: number[]): number {
  const m = v.reduce((a, b) => a + b, 0) / v.length;
  return Math.sqrt(v.reduce((a, b) => a + (b - m) ** 2, 0) / v.length);
}

export async function wakeContrast(page: Page, open: Open, c: ContrastCase): Promise<ContrastResult> {
  const base = { clock: 'manual', quality: c.quality ?? 'low', hud: false, controls: false, wind: c.wind, seed: 1 };
  // The pages that place the pixels run the smallest sim the option allows: the boat's motion
  // and ride, and so the camera, are the same to the last bit whatever the sim's size (the
  // hull rides the wind sea and its own trim), and their sea differs from the driven page's only
  // by the wake's heights, centimetres (at 40 m a pixel of the 640×360 buffer spans 6 cm).
  const run = async (debug: string | null): Promise<{ px: DrawnPixels; boat: { x: number; z: number; headingRad: number; speedMps: number } }> => {
    await open(debug ? { ...base, debug, simSize: PLACING_SIM_SIZE } : base);
    const boat = await drive(page, c, false);
    return { px: await drawnPixels(page), boat };
  };
  const placing = [await run('surface-xz'), await run('surface-y')];
  const [xz, y] = placing.map((r) => r.px) as [DrawnPixels, DrawnPixels];
  const main = await run(null);
  const boat = main.boat;
  // The placing pages' boat, and so their camera, must be the driven one's.
  for (const p of placing) {
    const a = JSON.stringify(p.boat), b = JSON.stringify(boat);
    if (a !== b) throw new Error(`the placing page's boat ${a} is not the driven page's ${b}`);
  }
  const exposure = (): Promise<number> => page.evaluate(() => window.wakefield!.stats.exposure);
  const mainExposure = await exposure();
  let without: DrawnPixels;
  if (c.reference === 'clear') {
    await calmWater(page);
    without = await drawnPixels(page);
  } else if (c.reference === 'far') {
    await page.evaluate(() => {
      const wf = window.wakefield!;
      wf.writeWater(wf.readWater());
    });
    without = await drawnPixels(page);
  } else {
    await open(base);
    await drive(page, c, true);
    await place(page, c, boat);
    without = await drawnPixels(page);
  }
  // The camera meters the view, not the wake (src/render/exposure.ts): at the same instant the
  // frame without the wake must be exposed as the one with it, or the measure would compare two
  // exposures.
  if (c.reference !== 'rest' && (await exposure()) !== mainExposure) throw new Error(`the frame without the wake was exposed otherwise (${await exposure()} against ${mainExposure})`);
  const unpack = (hi: number, lo: number): number => (hi * 256 + lo) / 65535;
  const unwrap = (v: number, ref: number): number => v + 256 * Math.round((ref - v) / 256);
  // Where each pixel's ray meets y = 0, from the view the page builds (no ride: metres off).
  const view = createView();
  updateView(view, c.camera as never, boat.x, boat.z, boat.headingRad, xz.w / xz.h);
  const m = view.view, pr = view.proj, eye = view.eye;
  const ground = (px: number, py: number): [number, number] | null => {
    const nx = (2 * (px + 0.5)) / xz.w - 1, ny = 1 - (2 * (py + 0.5)) / xz.h;
    const ax = nx / pr[0]!, ay = ny / pr[5]!;
    // The camera's right, up and back in world space are the view matrix's rows.
    const rx = ax * m[0]! + ay * m[1]! - m[2]!, ry = ax * m[4]! + ay * m[5]! - m[6]!, rz = ax * m[8]! + ay * m[9]! - m[10]!;
    if (ry >= -1e-6) return null;
    const t = -eye[1]! / ry;
    return [eye[0]! + t * rx, eye[2]! + t * rz];
  };
  const fx = -Math.sin(boat.headingRad), fz = -Math.cos(boat.headingRad);
  const tan = Math.tan((c.wedgeDeg * Math.PI) / 180);
  const diff: number[] = [], a: number[] = [], b: number[] = [];
  const bins = new Map<number, number[]>();
  const { w, h } = xz;
  for (let k = 0; k < w * h * 4; k += 4) {
    if (xz.data[k]! + xz.data[k + 1]! + xz.data[k + 2]! === 0) continue;
    const g = ground((k / 4) % w, Math.floor(k / 4 / w));
    if (!g) continue;
    const x = unwrap(unpack(xz.data[k]!, xz.data[k + 1]!) * 256, g[0]);
    const z = unwrap(unpack(xz.data[k + 2]!, y.data[k + 2]!) * 256, g[1]);
    const dx = x - boat.x, dz = z - boat.z;
    const behind = -(dx * fx + dz * fz);
    const across = Math.abs(dx * -fz + dz * fx);
    if (behind < c.behindM[0] || behind > c.behindM[1] || across < c.minAcrossM || across > behind * tan) continue;
    const la = lum(main.px.data, k), lb = lum(without.data, k);
    diff.push(la - lb);
    const bin = c.behindM[0] + 10 * Math.floor((behind - c.behindM[0]) / 10);
    if (!bins.has(bin)) bins.set(bin, []);
    bins.get(bin)!.push(la - lb);
    a.push(la);
    b.push(lb);
  }
  const sorted = [...diff].sort((p, q) => p - q);
  const q = (f: number): number => sorted[Math.min(sorted.length - 1, Math.floor(f * sorted.length))] ?? 0;
  const byDistance = [...bins.entries()].sort((p, q) => p[0] - q[0]).map(([fromM, v]) => ({ fromM, pixels: v.length, spread: std(v) }));
  return { spread: diff.length ? std(diff) : 0, range90: q(0.95) - q(0.05), pixels: diff.length, spreadWith: a.length ? std(a) : 0, spreadWithout: b.length ? std(b) : 0, byDistance };
}
