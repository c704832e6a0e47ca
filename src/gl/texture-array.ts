import type { GLContext } from './context.ts';

/** What a 2-D texture array is made with: fixed size and format, no filtering. */
export interface TextureArrayDescriptor {
  readonly width: number;
  readonly height: number;
  readonly layers: number;
  readonly internalFormat: number;
  readonly format: number;
  readonly type: number;
  /**
   * Mip levels, filtered and repeating (sampled where a tile repeats over the world); without
   * it, one level, NEAREST and clamped.
   */
  readonly mipLevels?: number;
  /** Contents of level 0 (layer after layer), or none. */
  readonly data?: ArrayBufferView | null;
}

/**
 * A 2-D texture array: NEAREST and clamped for render targets whose layers a pass writes at once
 * (Framebuffer.attachLayers) and the next reads with a computed layer (sampler2DArray); with
 * `mipLevels`, bilinear within the nearest level and repeating, for tiles filled from the CPU
 * (`upload`).
 */
export class TextureArray {
  handle: WebGLTexture | null;
  readonly desc: TextureArrayDescriptor;
  private readonly ctx: GLContext;

  constructor(ctx: GLContext, desc: TextureArrayDescriptor) {
    this.ctx = ctx;
    this.desc = desc;
    const { gl } = ctx;
    this.handle = gl.createTexture();
    ctx.resources.add('texture');
    gl.bindTexture(gl.TEXTURE_2D_ARRAY, this.handle);
    const levels = desc.mipLevels ?? 1;
    const mipped = desc.mipLevels !== undefined;
    // One level's taps, not two: software rendering pays per tap (docs/performance.md).
    gl.texParameteri(gl.TEXTURE_2D_ARRAY, gl.TEXTURE_MIN_FILTER, mipped ? gl.LINEAR_MIPMAP_NEAREST : gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D_ARRAY, gl.TEXTURE_MAG_FILTER, mipped ? gl.LINEAR : gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D_ARRAY, gl.TEXTURE_WRAP_S, mipped ? gl.REPEAT : gl.CLAMP_TO_EDGE);
    gl.texParameteri(gl.TEXTURE_2D_ARRAY, gl.TEXTURE_WRAP_T, mipped ? gl.REPEAT : gl.CLAMP_TO_EDGE);
    gl.texParameteri(gl.TEXTURE_2D_ARRAY, gl.TEXTURE_MAX_LEVEL, levels - 1);
    for (let l = 0; l < levels; l++) {
      gl.texImage3D(gl.TEXTURE_2D_ARRAY, l, desc.internalFormat, Math.max(1, desc.width >> l), Math.max(1, desc.height >> l), desc.layers, 0, desc.format, desc.type, l === 0 ? (desc.data ?? null) : null);
    }
    gl.bindTexture(gl.TEXTURE_2D_ARRAY, null);
  }

  /** Fills one level of one layer from RGBA float texels (converted to the texture's format). */
  upload(level: number, layer: number, texels: Float32Array): void {
    const { gl } = this.ctx;
    const d = this.desc;
    gl.bindTexture(gl.TEXTURE_2D_ARRAY, this.handle);
    gl.texSubImage3D(gl.TEXTURE_2D_ARRAY, level, 0, 0, layer, Math.max(1, d.width >> level), Math.max(1, d.height >> level), 1, gl.RGBA, gl.FLOAT, texels);
    gl.bindTexture(gl.TEXTURE_2D_ARRAY, null);
  }

  dispose(): void {
    if (!this.handle) return;
    this.ctx.gl.deleteTexture(this.handle);
    this.handle = null;
    this.ctx.resources.remove('texture');
  }
}
