import type { SimParams } from './params.ts';

// The dispersive step's grid facts, shared by the GPU step (spectral.ts) and its CPU twin
// (spectral-reference.ts), and free of GL so the reference runs in Node.

/** The FFT grid: the smallest power of two holding the domain (the rest is zero padding). */
export function fftSize(n: number): number {
  let m = 1;
  while (m < n) m *= 2;
  return m;
}

/** Stage spans of a radix-2 Stockham transform of length `len`: 1, 2, 4, … len/2. */
export function stockhamSpans(len: number): number[] {
  const spans: number[] = [];
  for (let ns = 1; ns < len; ns *= 2) spans.push(ns);
  return spans;
}

/** The wavenumber of a wave 4 cells long: above it, the short-wave damping ramps in. */
export function shortWaveK(p: SimParams): number {
  return (2 * Math.PI) / (4 * p.cellSizeM);
}
