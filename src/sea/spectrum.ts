import { GRAVITY_MPS2 as GRAVITY } from '../math/physics.ts';

/**
 * The wind sea's spectrum: a fully developed sea (Pierson–Moskowitz) with cos^2s(θ/2)
 * spreading about the wind, as a wavenumber spectrum for the cascades (src/sea/cascade.ts).
 * docs/physics.md ("The wind sea") has the facts and the derivation. No GL, no DOM.
 */

/** Pierson–Moskowitz's constants (docs/physics.md): α, and ωp = PEAK·g/U. */
export const PM_ALPHA = 8.1e-3;
export const PM_PEAK = 0.877;
/** Spreading exponent s of D(θ) ∝ cos^2s(θ/2): half power about 42° either side of the wind. */
export const SPREAD_S = 5;

/** Peak angular frequency (rad/s), peak period (s), peak wavelength (m), significant height (m). */
export function pmPeak(windMps: number): { omegaP: number; periodS: number; wavelengthM: number; hsM: number } {
  const omegaP = (PM_PEAK * GRAVITY) / windMps;
  return {
    omegaP,
    periodS: (2 * Math.PI) / omegaP,
    wavelengthM: (2 * Math.PI * GRAVITY) / (omegaP * omegaP),
    hsM: 4 * Math.sqrt(PM_ALPHA / 5) * GRAVITY / (omegaP * omegaP),
  };
}

/** S(ω) (m²·s): Pierson–Moskowitz. */
export function pmOmega(omega: number, omegaP: number): number {
  if (omega <= 0) return 0;
  const r = omegaP / omega;
  // Far below the peak the exponential is 0 and ω⁻⁵ overflows: 0, not 0·∞.
  if (r > 8) return 0;
  return ((PM_ALPHA * GRAVITY * GRAVITY) / omega ** 5) * Math.exp(-1.25 * r * r * r * r);
}

/** The spreading's normalisation: 1 / ∫ cos^2s(θ/2) dθ over −π…π. */
const SPREAD_NORM = (() => {
  const n = 4096;
  let sum = 0;
  for (let i = 0; i < n; i++) {
    const th = -Math.PI + ((i + 0.5) * 2 * Math.PI) / n;
    sum += Math.cos(th / 2) ** (2 * SPREAD_S);
  }
  return 1 / ((sum * 2 * Math.PI) / n);
})();

/**
 * The directional wavenumber spectrum S(kx, kz) (m⁴): variance per unit area of wavenumber, for
 * waves travelling along k, the wind travelling along (wx, wz).
 */
export function windSpectrum(kx: number, kz: number, omegaP: number, wx: number, wz: number): number {
  const k = Math.hypot(kx, kz);
  if (k === 0) return 0;
  const omega = Math.sqrt(GRAVITY * k);
  // S(k) = S(ω)·dω/dk for deep water, ω = √(g·k); per unit area of (kx, kz): S(k)·D(θ)/k.
  const sk = pmOmega(omega, omegaP) * (GRAVITY / (2 * omega));
  const cosTheta = (kx * wx + kz * wz) / k;
  // cos²(θ/2) = (1 + cos θ)/2.
  const d = SPREAD_NORM * Math.max((1 + cosTheta) / 2, 0) ** SPREAD_S;
  return (sk * d) / k;
}

/** The direction the wind blows toward, unit (x, z), for the compass direction it blows from. */
export function windToward(windFromDeg: number): [number, number] {
  const a = (windFromDeg * Math.PI) / 180;
  // From 0° the wind comes from −z, so it blows toward +z; from 90° it comes from +x.
  return [-Math.sin(a), Math.cos(a)];
}
