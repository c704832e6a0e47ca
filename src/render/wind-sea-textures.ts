import type { GLContext } from '../gl/context.ts';
import { TextureArray } from '../gl/texture-array.ts';
import type { WindSea } from '../sea/wind-sea.ts';

/**
 * The wind sea's cascades on the GPU: two half-float texture arrays, one layer per cascade,
 * each with its mip chain (box-filtered here, so a distant vertex or pixel sees the tile's
 * waves averaged over its footprint instead of aliased):
 *   disp  RGBA = (Dx, h, Dz, 0) m, for the sea's vertices;
 *   slope RGBA = (∂h/∂x, ∂h/∂z, foam, 0), for its fragments.
 * Filled from the CPU fields of src/sea/wind-sea.ts whenever they changed (once per frame at
 * most): the sea drawn is exactly the sea `seaHeightAt` reads.
 */
export class WindSeaTextures {
  readonly disp: TextureArray | null;
  readonly slope: TextureArray | null;
  private readonly levels: number;
  private version = -1;
  /** Each level's texels, reused. */
  private readonly scratch: Float32Array[];

  constructor(ctx: GLContext, sea: WindSea) {
    const { gl } = ctx;
    const layers = sea.cascades.length;
    const n = sea.cascades[0]?.n ?? 1;
    this.levels = Math.log2(n) + 1;
    this.scratch = [];
    for (let l = 1; l < this.levels; l++) this.scratch.push(new Float32Array(Math.max(1, n >> l) ** 2 * 4));
    if (layers === 0) {
      this.disp = this.slope = null;
      return;
    }
    const desc = { width: n, height: n, layers, internalFormat: gl.RGBA16F, format: gl.RGBA, type: gl.HALF_FLOAT, mipLevels: this.levels };
    this.disp = new TextureArray(ctx, desc);
    this.slope = new TextureArray(ctx, desc);
  }

  /** Uploads the fields if the sea moved on since the last upload. */
  update(sea: WindSea): void {
    if (!this.disp || !this.slope || sea.version === this.version) return;
    this.version = sea.version;
    sea.cascades.forEach((c, layer) => {
      // A cascade that only shades has no displacement: its layer stays as made, zeros.
      if (c.geometry) this.chain(this.disp!, layer, c.disp, c.n);
      this.chain(this.slope!, layer, c.slope, c.n);
    });
  }

  private chain(t: TextureArray, layer: number, base: Float32Array, n: number): void {
    t.upload(0, layer, base);
    let src = base;
    for (let l = 1; l < this.levels; l++) {
      const m = Math.max(1, n >> l), s = m * 2;
      const dst = this.scratch[l - 1]!;
      for (let j = 0; j < m; j++) {
        for (let i = 0; i < m; i++) {
          const a = ((2 * j) * s + 2 * i) * 4, b = a + 4, c = a + s * 4, d = c + 4;
          const o = (j * m + i) * 4;
          for (let ch = 0; ch < 4; ch++) dst[o + ch] = 0.25 * (src[a + ch]! + src[b + ch]! + src[c + ch]! + src[d + ch]!);
        }
      }
      t.upload(l, layer, dst);
      src = dst;
    }
  }

  dispose(): void {
    this.disp?.dispose();
    this.slope?.dispose();
  }
}
