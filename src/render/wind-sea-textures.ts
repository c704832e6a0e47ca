import type { GLContext } from '../gl/context.ts';
import { Texture2D } from '../gl/texture.ts';
import { TextureArray } from '../gl/texture-array.ts';
import { FINEST_RATIO } from '../sea/cascade.ts';
import type { WindSea } from '../sea/wind-sea.ts';

/**
 * The wind sea's cascades on the GPU, each field with its mip chain (box-filtered here, so a
 * distant vertex or pixel sees the tile's waves averaged over its footprint instead of aliased):
 *   disp  RGBA = (Dx, h, Dz, 0) m, a half-float array (a layer per cascade), for the vertices;
 *   slope RGBA = (∂h/∂x, ∂h/∂z, compression, 0), the same, for the cascades the vertices or a
 *     fragment tap each read (those before `sumFrom`);
 *   sum   the slopes of the cascades from `sumFrom` on (the finest one or two) added into one
 *     repeating tile of bytes over their range (`sumRange`), so the sea's fragments read both
 *     in one filtered tap.
 * Filled from the CPU fields of src/sea/cascade.ts whenever they changed (once per frame at
 * most): the sea drawn is exactly the sea `seaHeightAt` reads.
 *
 * The sum is made here, not by a pass into the texture: a software renderer samples a texture
 * that a pass has just drawn about 5 ms a frame dearer at 640×360 than one uploaded, more than
 * the sum costs on the CPU (docs/performance.md, "The wind sea").
 */
export class WindSeaTextures {
  readonly disp: TextureArray | null;
  readonly slope: TextureArray | null;
  /** The summed slopes of cascades sumFrom… (one or two), over the larger one's tile, 8 bits a channel. */
  readonly sum: Texture2D | null;
  /**
   * What the sum's channels span at the last update: a texel t (0…1) is the value
   * (255·t − 127) / 127 × range, slopes (x, y) in range[0], the compression (z) in range[1].
   */
  readonly sumRange = new Float32Array(2);
  /** The first cascade `sum` holds. */
  readonly sumFrom: number;
  private version = -1;
  /** The sum's level 0, and each level below level 0 of either size, reused. */
  private readonly sumBytes: Uint8Array;
  private readonly sumRow: Float32Array;
  private readonly scratch = new Map<number, Float32Array>();

  /** `sumFrom`: the first cascade summed into `sum`; the one after it, if any, is summed with it. */
  constructor(ctx: GLContext, sea: WindSea, sumFrom = Math.max(0, sea.cascades.length - 2)) {
    const { gl } = ctx;
    const layers = sea.cascades.length;
    const n = sea.cascades[0]?.n ?? 1;
    this.sumFrom = sumFrom;
    if (layers === 0) {
      this.disp = this.slope = this.sum = null;
      this.sumBytes = new Uint8Array(0);
      this.sumRow = new Float32Array(0);
      return;
    }
    const summed = layers - sumFrom;
    if (summed < 1 || summed > 2) throw new RangeError(`WindSeaTextures: the sum holds one or two cascades, not ${summed}`);
    if (summed === 2) {
      const ratio = sea.cascades[sumFrom]!.tileM / sea.cascades[sumFrom + 1]!.tileM;
      if (Math.abs(ratio - FINEST_RATIO) > 1e-9) throw new RangeError(`WindSeaTextures: the two summed tiles must be ${FINEST_RATIO} apart, not ${ratio}`);
    }
    const desc = { width: n, height: n, layers, internalFormat: gl.RGBA16F, format: gl.RGBA, type: gl.HALF_FLOAT, mipLevels: Math.log2(n) + 1 };
    this.disp = new TextureArray(ctx, desc);
    this.slope = new TextureArray(ctx, desc);
    const size = summed === 2 ? n * FINEST_RATIO : n;
    this.sumBytes = new Uint8Array(size * size * 4);
    this.sumRow = new Float32Array(n * 3);
    // Bilinear within the nearest level, repeating, as the arrays (one level's taps, not two);
    // made with its levels, each filled from the CPU. 8 bits, not half floats: a software
    // renderer's filtered tap of RGBA16F costs about 2.5 ms a frame more at 640×360 (it decodes
    // every half), and 8 bits over the field's own range resolve its slopes to under 1 %.
    this.sum = new Texture2D(ctx, { width: size, height: size, internalFormat: gl.RGBA8, format: gl.RGBA, type: gl.UNSIGNED_BYTE, wrap: gl.REPEAT, mipmaps: 'nearest-level' });
  }

  /** Uploads the fields if the sea moved on since the last upload, and their sum. */
  update(sea: WindSea): void {
    if (!this.disp || !this.slope || !this.sum || sea.version === this.version) return;
    this.version = sea.version;
    sea.cascades.forEach((c, layer) => {
      // A cascade that only shades has no displacement: its layer stays as made, zeros.
      if (c.geometry) this.chain(c.disp, c.n, (l, t) => this.disp!.upload(l, layer, t));
      // The summed ones are read only through the sum.
      if (layer < this.sumFrom) this.chain(c.slope, c.n, (l, t) => this.slope!.upload(l, layer, t));
    });
    const coarse = sea.cascades[this.sumFrom]!;
    const fine = sea.cascades[this.sumFrom + 1];
    // The range: the two fields' bounds added (the bilinear blend stays within the larger's).
    const ranges = this.sumRange;
    ranges[0] = ranges[1] = 1e-6;
    for (let layer = this.sumFrom; layer < sea.cascades.length; layer++) {
      let sm = 0, cm = 0;
      const f = sea.cascades[layer]!.slope;
      for (let p = 0; p < f.length; p += 4) {
        const x = Math.abs(f[p]!), z = Math.abs(f[p + 1]!), q = Math.abs(f[p + 2]!);
        if (x > sm) sm = x;
        if (z > sm) sm = z;
        if (q > cm) cm = q;
      }
      ranges[0] += sm;
      ranges[1] += cm;
    }
    const bytes = fine ? sumFinest(coarse.slope, fine.slope, coarse.n, ranges[0]!, ranges[1]!, this.sumBytes, this.sumRow) : encodeField(coarse.slope, ranges[0]!, ranges[1]!, this.sumBytes);
    // Level 0 from here, the levels below by the GPU's box filter (as the arrays' chains).
    this.sum.upload(bytes, this.sum.desc.type, true);
  }

  /** Gives `upload` level 0 (`base`, n×n RGBA) and each level below it, box-filtered. */
  private chain(base: Float32Array, n: number, upload: (level: number, texels: Float32Array) => void): void {
    upload(0, base);
    let src = base;
    for (let l = 1, m = n >> 1; m >= 1; l++, m >>= 1) {
      const s = m * 2;
      let dst = this.scratch.get(m);
      if (!dst) this.scratch.set(m, (dst = new Float32Array(m * m * 4)));
      for (let j = 0; j < m; j++) {
        for (let i = 0; i < m; i++) {
          const a = ((2 * j) * s + 2 * i) * 4, b = a + 4, c = a + s * 4, d = c + 4;
          const o = (j * m + i) * 4;
          for (let ch = 0; ch < 4; ch++) dst[o + ch] = 0.25 * (src[a + ch]! + src[b + ch]! + src[c + ch]! + src[d + ch]!);
        }
      }
      upload(l, dst);
      src = dst;
    }
  }

  dispose(): void {
    this.disp?.dispose();
    this.slope?.dispose();
    this.sum?.dispose();
  }
}

/**
 * Two tiles' fields (n×n RGBA each, texel (0, 0) at world 0), the second's tile exactly
 * FINEST_RATIO times smaller, summed over the larger tile at FINEST_RATIO·n texels a side and
 * written as bytes (127 + 127·v / range: slopes x, y over `slopeRange`, the compression z over
 * `squeezeRange`; each sum must lie within its range). Texel p lies at world p·L / (4n), on the
 * finer tile's texel p mod n, and between the larger's texels p/4 and p/4 + 1, bilinearly (as
 * a fragment would have sampled it alone). @returns `out`.
 */
export function sumFinest(coarse: Float32Array, fine: Float32Array, n: number, slopeRange: number, squeezeRange: number, out: Uint8Array, row: Float32Array = new Float32Array(n * 3)): Uint8Array {
  const r = FINEST_RATIO;
  const size = n * r;
  const mask = n - 1;
  const ks = 127 / slopeRange, kc = 127 / squeezeRange;
  for (let j = 0; j < size; j++) {
    // The larger tile's two rows about this one, blended once for the whole row.
    const j0 = (j / r) | 0, j1 = (j0 + 1) & mask, fj = (j - j0 * r) / r;
    for (let i = 0; i < n; i++) {
      const a = (j0 * n + i) * 4, c = (j1 * n + i) * 4;
      for (let ch = 0; ch < 3; ch++) row[i * 3 + ch] = coarse[a + ch]! + (coarse[c + ch]! - coarse[a + ch]!) * fj;
    }
    const fr = (j & mask) * n;
    for (let i = 0; i < size; i++) {
      const i0 = (i / r) | 0, i1 = (i0 + 1) & mask, fi = (i - i0 * r) / r;
      const a = i0 * 3, b = i1 * 3;
      const f = (fr + (i & mask)) * 4;
      const o = (j * size + i) * 4;
      // A Uint8Array truncates: 127.5 + x rounds 127 + x to the nearest byte.
      out[o] = 127.5 + (row[a]! + (row[b]! - row[a]!) * fi + fine[f]!) * ks;
      out[o + 1] = 127.5 + (row[a + 1]! + (row[b + 1]! - row[a + 1]!) * fi + fine[f + 1]!) * ks;
      out[o + 2] = 127.5 + (row[a + 2]! + (row[b + 2]! - row[a + 2]!) * fi + fine[f + 2]!) * kc;
      out[o + 3] = 127;
    }
  }
  return out;
}

/** One field (RGBA floats) as bytes, as sumFinest writes them. @returns `out`. */
export function encodeField(field: Float32Array, slopeRange: number, squeezeRange: number, out: Uint8Array): Uint8Array {
  const ks = 127 / slopeRange, kc = 127 / squeezeRange;
  for (let p = 0; p < field.length; p += 4) {
    out[p] = 127.5 + field[p]! * ks;
    out[p + 1] = 127.5 + field[p + 1]! * ks;
    out[p + 2] = 127.5 + field[p + 2]! * kc;
    out[p + 3] = 127;
  }
  return out;
}
