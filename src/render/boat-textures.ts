import { mulberry32 } from '../math/scalar.ts';

/**
 * The boat's two textures, generated at start-up (RGBA8, luminance-like detail that each part's
 * colour tints): painted/varnished wood planks for the hull and trim, brushed metal for the
 * motor, tiller and propeller. u runs along the boat, v around the hull (scripts/make-boat.mjs).
 */
export function makeWoodTexels(size: number, seed: number): Uint8Array {
  const rnd = mulberry32(seed ^ 0x5eed);
  const planks = 8;
  const shade = Array.from({ length: planks }, () => 0.86 + 0.14 * rnd());
  const phase = Array.from({ length: planks * 4 }, () => rnd() * Math.PI * 2);
  const out = new Uint8Array(size * size * 4);
  for (let j = 0; j < size; j++) {
    const v = j / size;
    const p = Math.floor(v * planks);
    const within = v * planks - p;
    // A dark seam between planks.
    const seam = Math.min(within, 1 - within) < 0.035 ? 0.55 : 1;
    for (let i = 0; i < size; i++) {
      const u = i / size;
      // Grain: long stretched waves along u, wobbling across.
      const g =
        0.5 +
        0.5 * Math.sin((within * 9 + 0.8 * Math.sin(u * 6.283 * 3 + phase[p]) + 0.3 * Math.sin(u * 6.283 * 11 + phase[p + planks])) * 6.283);
      const grain = 0.9 + 0.1 * g * g;
      const l = Math.max(0, Math.min(1, shade[p] * grain * seam));
      const k = (j * size + i) * 4;
      out[k] = out[k + 1] = out[k + 2] = Math.round(255 * l);
      out[k + 3] = 255;
    }
  }
  return out;
}

export function makeMetalTexels(size: number, seed: number): Uint8Array {
  const rnd = mulberry32(seed ^ 0x3e7a1);
  const out = new Uint8Array(size * size * 4);
  const rows = new Float32Array(size);
  for (let j = 0; j < size; j++) rows[j] = rnd();
  for (let j = 0; j < size; j++) {
    for (let i = 0; i < size; i++) {
      // Brushed: streaks along u, a little speckle.
      const streak = 0.6 * rows[j] + 0.4 * rows[(j + 1) % size];
      const l = 0.82 + 0.1 * streak + 0.08 * rnd();
      const k = (j * size + i) * 4;
      out[k] = out[k + 1] = out[k + 2] = Math.round(255 * Math.min(1, l));
      out[k + 3] = 255;
    }
  }
  return out;
}
