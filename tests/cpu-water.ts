/**
 * The page's water on the CPU, for the physics tests in Node: the boat (src/world/boat.ts), the
 * domain that follows it (src/sim/domain.ts) and the sim's CPU twin for the wave mode
 * (src/sim/reference.ts for the springs, src/sim/spectral-reference.ts for deep water), stepped
 * in the order the page steps them. tests/browser/sim.spec.ts holds the page's GPU step to
 * these same classes, so what the physics tests prove here holds for the page.
 *
 * ```ts
 * const w = new CpuWater('dispersive', 512);
 * w.setBoat({ throttle: 1 });
 * w.step(600);
 * const { field, boat } = w.read(); // as readWater() and boat give them in the page
 * ```
 */
import { Boat } from '../src/world/boat.ts';
import { holdThrottle } from './wake-physics-plan.ts';
import { Domain, FINE_BEHIND } from '../src/sim/domain.ts';
import { defaultSimParams, type SimParams } from '../src/sim/params.ts';
import { ReferenceSim } from '../src/sim/reference.ts';
import { SpectralReference } from '../src/sim/spectral-reference.ts';
import { hullFromBounds, type HullPose, type HullShape } from '../src/sim/hull.ts';
import { parseObj } from '../src/model/obj.ts';
import type { WavesMode } from '../src/types.ts';
import type { WaterField } from './wake-analysis.ts';
import { readFileSync } from 'node:fs';

export type WaveMode = WavesMode;
export const WAVE_MODES: readonly WaveMode[] = ['dispersive', 'springs'];

/** The hull of the page's default model, as the page makes it (the sim's footprint). */
export const PAGE_HULL: HullShape = hullFromBounds(parseObj(readFileSync('public/models/boat.obj', 'utf8'), 'boat.obj').groupBounds('outer_hull')!);

export const STEP_S = 1 / 60;
export const steps = (seconds: number): number => Math.round(seconds / STEP_S);

export interface Read {
  field: WaterField & { height: Float32Array; velocity: Float32Array; spray: Float32Array };
  boat: { x: number; z: number; headingRad: number; speedMps: number };
}

export class CpuWater {
  readonly p: SimParams;
  readonly domain: Domain;
  readonly sim: ReferenceSim | SpectralReference;
  private readonly now: HullPose = { x: 0, z: 0, headingRad: 0 };
  private readonly prev: HullPose = { x: 0, z: 0, headingRad: 0 };

  readonly hull: HullShape;
  readonly boat: Boat;

  /**
   * `boat` may be another room's (a World's), which then moves it; `water()` only forces the
   * water. `whiteWater: false` leaves the twin's spray out (the physics tests read only the
   * waves).
   */
  constructor(readonly mode: WaveMode, size: number, o: { hull?: HullShape; params?: Partial<SimParams>; boat?: Boat; whiteWater?: boolean } = {}) {
    this.hull = o.hull ?? PAGE_HULL;
    this.boat = o.boat ?? new Boat();
    this.p = { ...defaultSimParams(size, mode), ...o.params };
    this.sim = mode === 'springs' ? new ReferenceSim(this.p, undefined, o.whiteWater ?? true) : new SpectralReference(this.p, o.whiteWater ?? true);
    this.domain = new Domain(size, this.p.cellSizeM, FINE_BEHIND);
    this.domain.reset(0, 0);
  }

  setBoat(state: Partial<Record<'x' | 'z' | 'headingRad' | 'speedMps' | 'throttle' | 'rudder', number>>): void {
    this.boat.set(state);
  }

  /** n fixed steps: the boat moves, the domain follows it, the water is forced from the old pose to the new. */
  step(n: number): void {
    const b = this.boat;
    for (let s = 0; s < n; s++) {
      const px = b.x, pz = b.z, ph = b.headingRad;
      b.step(this.p.dtS);
      this.water(px, pz, ph);
    }
  }

  /** One step of the water alone, the boat having moved from (px, pz, ph) to where it is. */
  water(px: number, pz: number, ph: number): void {
    const b = this.boat, d = this.domain;
    d.update(b.x, b.z, b.headingRad);
    d.toLocal(this.now, b.x, b.z, b.headingRad);
    d.toLocal(this.prev, px, pz, ph);
    this.sim.step(d.shiftX, d.shiftZ, this.hull, this.now, this.prev);
  }

  /** The wake's height at world (x, z), bilinear between cell centres; 0 off the domain. */
  heightAt(x: number, z: number): number {
    const n = this.p.size, dx = this.p.cellSizeM;
    const fi = (x - this.domain.originX) / dx, fj = (z - this.domain.originZ) / dx;
    const i = Math.floor(fi), j = Math.floor(fj);
    if (i < 0 || j < 0 || i + 1 >= n || j + 1 >= n) return 0;
    const a = fi - i, c = fj - j, h = this.sim.height;
    return (1 - c) * ((1 - a) * h[j * n + i]! + a * h[j * n + i + 1]!) + c * ((1 - a) * h[(j + 1) * n + i]! + a * h[(j + 1) * n + i + 1]!);
  }

  /** A copy of the water and the boat, as readWater() and boat give them. */
  read(): Read {
    const s = this.sim;
    return {
      field: { size: this.p.size, cellSizeM: this.p.cellSizeM, originX: this.domain.originX, originZ: this.domain.originZ, height: s.height.slice(), velocity: s.velocity.slice(), spray: s.spray.slice() },
      boat: { x: this.boat.x, z: this.boat.z, headingRad: this.boat.headingRad, speedMps: this.boat.speedMps },
    };
  }

  /** Puts heights back, as writeWater() does (the dispersive step then keeps their sum). */
  writeHeight(height: Float32Array): void {
    this.sim.height.set(height);
    if (this.sim instanceof SpectralReference) {
      let v = 0;
      for (let k = 0; k < height.length; k++) v += height[k]!;
      this.sim.volume = v;
    }
  }

  /**
   * From rest, brings the boat up to U along heading 0 (−z) over rampS with a cosine ramp, each
   * speed set with the throttle that holds it, then holds U; reads the water after each of
   * `readAtS` seconds of holding (ascending), as the browser's physics tests did.
   */
  drive(speedMps: number, rampS: number, readAtS: readonly number[]): Read[] {
    const ramp = steps(rampS);
    const at = (u: number) => ({ speedMps: u, throttle: holdThrottle(u) });
    for (let s = 0; s < ramp; s += 6) {
      this.setBoat(at(speedMps * 0.5 * (1 - Math.cos(Math.PI * Math.min(1, (s + 6) / ramp)))));
      this.step(6);
    }
    this.setBoat(at(speedMps));
    const out: Read[] = [];
    let held = 0;
    for (const t of readAtS) {
      const n = steps(t);
      this.step(n - held);
      held = n;
      out.push(this.read());
    }
    return out;
  }
}
