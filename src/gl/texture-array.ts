import type { GLContext } from './context.ts';

/** What a 2-D texture array is made with: fixed size and format, no filtering. */
export interface TextureArrayDescriptor {
  readonly width: number;
  readonly height: number;
  readonly layers: number;
  readonly internalFormat: number;
  readonly format: number;
  readonly type: number;
  /** Contents (layer after layer), or none. */
  readonly data?: ArrayBufferView | null;
}

/**
 * A 2-D texture array (NEAREST, clamped), for render targets whose layers a pass writes at once
 * (Framebuffer.attachLayers) and the next reads with a computed layer (sampler2DArray).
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
    gl.texParameteri(gl.TEXTURE_2D_ARRAY, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D_ARRAY, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D_ARRAY, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
    gl.texParameteri(gl.TEXTURE_2D_ARRAY, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
    gl.texImage3D(gl.TEXTURE_2D_ARRAY, 0, desc.internalFormat, desc.width, desc.height, desc.layers, 0, desc.format, desc.type, desc.data ?? null);
    gl.bindTexture(gl.TEXTURE_2D_ARRAY, null);
  }

  dispose(): void {
    if (!this.handle) return;
    this.ctx.gl.deleteTexture(this.handle);
    this.handle = null;
    this.ctx.resources.remove('texture');
  }
}
