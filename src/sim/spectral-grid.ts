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
