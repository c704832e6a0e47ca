import type { SimParams } from './params.ts';

// The dispersive step's grid facts, shared by the GPU step (spectral.ts) and its CPU twin
// (spectral-reference.ts), and free of GL so the reference runs in Node.

/** The FFT grid: the smallest power of two holding the domain (the rest is zero padding). */
export function fftSize(n: number): number {
  let m = 1;
  while (m < n) m *= 2;
  return m;
}

/** The wavenumber of a wave 4 cells long: above it, the short-wave damping ramps in. */
export function shortWaveK(p: SimParams): number {
  return (2 * Math.PI) / (4 * p.cellSizeM);
}

/**
 * The extra amplitude decay (1/s) of a wave of wavenumber k: none up to fromK (shortWaveK, a
 * wave 4 cells long), rising as the square of (k − fromK)/fromK to ratePerS at twice fromK (2
 * cells), which the grid resolves too poorly to keep (docs/physics.md, "The dispersive step").
 */
export function shortWaveDecay(k: number, fromK: number, ratePerS: number): number {
  const over = Math.min(Math.max((k - fromK) / fromK, 0), 1);
  return ratePerS * over * over;
}

/**
 * n radix-2 stages as FFT passes of at most 2^maxLog stages each (shaders/fft.frag), as even as
 * possible, the larger first: 8 → 3, 3, 2; 7 → 3, 2, 2.
 */
export function splitStages(n: number, maxLog: number): number[] {
  const passes = Math.ceil(n / maxLog);
  const out: number[] = [];
  for (let i = 0; i < passes; i++) out.push(Math.floor(n / passes) + (i < n % passes ? 1 : 0));
  return out;
}

/** v's lowest `bits` bits in reverse order. */
function bitReverse(v: number, bits: number): number {
  let r = 0;
  for (let i = 0; i < bits; i++) r = (r << 1) | ((v >> i) & 1);
  return r;
}

/**
 * shaders/spectral-rotate.frag's uCoef, in double precision: for each texel (xf, y) of its
 * M × M/4 output and half h, layers 2h and 2h + 1 hold (c₁, s₁/ω₁, ω₁·s₁, c₂) and (s₂/ω₂,
 * ω₂·s₂, mirror, k), c = d·cos ωΔ and s = d·sin ωΔ with d the mode's decay over the step, for
 * the modes (kx, k) and (kx, k + M/2) of column index qy = y + h·M/4 (k its bit reversal) and
 * column xf, whose row index qx = (xf mod M/rr)·rr + xf / (M/rr) (rr: the radix of the rows'
 * last forward pass, shaders/fft.frag) is kx's bit reversal; mirror = xf′ + M·qy′, where the
 * mode pair of (−kx, M/2 − k) is stored. Layer after layer, RGBA.
 */
export function rotationTable(p: SimParams, m: number, rr: number): Float32Array {
  const bits = Math.round(Math.log2(m));
  const out = new Float32Array(m * (m / 4) * 4 * 4);
  const dt = p.dtS;
  const k4 = shortWaveK(p);
  const wn = (idx: number, n: number): number => (2 * Math.PI * (idx < n / 2 ? idx : idx - n)) / (n * p.cellSizeM);
  // (c, s/ω, ω·s) of the mode (kx, kz), indices in 0 … M − 1.
  const turn = (kx: number, kz: number): [number, number, number] => {
    const k = Math.hypot(wn(kx, m), wn(kz, m));
    if (k === 0) return [1, dt, 0];
    const omega = Math.sqrt(p.gravityMps2 * k);
    const d = Math.exp(-(0.5 * p.dampingPerS + shortWaveDecay(k, k4, p.shortWaveDampingPerS)) * dt);
    const c = Math.cos(omega * dt), s = Math.sin(omega * dt);
    return [d * c, (d * s) / omega, d * omega * s];
  };
  const xfOf = (qx: number): number => (qx % rr) * (m / rr) + Math.floor(qx / rr);
  for (let h = 0; h < 2; h++) {
    for (let y = 0; y < m / 4; y++) {
      const qy = y + (h * m) / 4;
      const k = bitReverse(qy, bits - 1);
      const kb = (m / 2 - k) % (m / 2);
      const mirrorQy = bitReverse(kb, bits - 1);
      for (let xf = 0; xf < m; xf++) {
        const qx = (xf % (m / rr)) * rr + Math.floor(xf / (m / rr));
        const kx = bitReverse(qx, bits);
        const mirrorXf = xfOf(bitReverse((m - kx) % m, bits));
        const [c1, so1, os1] = turn(kx, k);
        const [c2, so2, os2] = turn(kx, k + m / 2);
        const a = (((2 * h) * (m / 4) + y) * m + xf) * 4;
        const b = (((2 * h + 1) * (m / 4) + y) * m + xf) * 4;
        out.set([c1, so1, os1, c2], a);
        out.set([so2, os2, mirrorXf + m * mirrorQy, k], b);
      }
    }
  }
  return out;
}
