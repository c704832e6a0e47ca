import type { GLContext } from './context.ts';

export interface Texture2DDescriptor {
  readonly width: number;
  readonly height: number;
  /** e.g. gl.RGBA32F, gl.RGBA16F, gl.RGBA8. */
  readonly internalFormat: number;
  readonly format: number;
  readonly type: number;
  /** gl.LINEAR or gl.NEAREST for both min and mag (LINEAR_MIPMAP_LINEAR with `mipmaps`). */
  readonly filter?: number;
  /** gl.CLAMP_TO_EDGE unless given. */
  readonly wrap?: number;
  /**
   * true: trilinear (LINEAR_MIPMAP_LINEAR). 'nearest-level': bilinear in the nearest level
   * (LINEAR_MIPMAP_NEAREST), one level's taps instead of two, for noise where a change of
   * level does not show.
   */
  readonly mipmaps?: boolean | 'nearest-level';
  readonly data?: ArrayBufferView | null;
}

/** Human names for the formats we use, for error messages. */
export function formatName(gl: WebGL2RenderingContext, internalFormat: number): string {
  switch (internalFormat) {
    case gl.RGBA32F: return 'RGBA32F';
    case gl.RGBA16F: return 'RGBA16F';
    case gl.RGBA8: return 'RGBA8';
    case gl.R32F: return 'R32F';
    case gl.R16F: return 'R16F';
    case gl.RG16F: return 'RG16F';
    case gl.DEPTH_COMPONENT24: return 'DEPTH_COMPONENT24';
    case gl.DEPTH_COMPONENT16: return 'DEPTH_COMPONENT16';
    default: return `0x${internalFormat.toString(16)}`;
  }
}

/** A 2-D texture with fixed format; size can change with resize() (contents are lost). */
export class Texture2D {
  handle: WebGLTexture | null;
  width: number;
  height: number;
  readonly desc: Texture2DDescriptor;
  private readonly ctx: GLContext;

  constructor(ctx: GLContext, desc: Texture2DDescriptor) {
    this.ctx = ctx;
    this.desc = desc;
    this.width = desc.width;
    this.height = desc.height;
    const { gl } = ctx;
    this.handle = gl.createTexture();
    ctx.resources.add('texture');
    gl.bindTexture(gl.TEXTURE_2D, this.handle);
    const filter = desc.filter ?? gl.LINEAR;
    const wrap = desc.wrap ?? gl.CLAMP_TO_EDGE;
    const minFilter = desc.mipmaps === 'nearest-level' ? gl.LINEAR_MIPMAP_NEAREST : desc.mipmaps ? gl.LINEAR_MIPMAP_LINEAR : filter;
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, minFilter);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, filter);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, wrap);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, wrap);
    gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
    gl.texImage2D(gl.TEXTURE_2D, 0, desc.internalFormat, desc.width, desc.height, 0, desc.format, desc.type, desc.data ?? null);
    if (desc.mipmaps) gl.generateMipmap(gl.TEXTURE_2D);
    gl.bindTexture(gl.TEXTURE_2D, null);
  }

  /**
   * Replaces level 0 with `data` (width×height texels in the descriptor's format, of `type`:
   * FLOAT data fills an RGBA16F texture too); `mipmaps`: then remakes the levels below it with
   * the GPU's box filter.
   */
  upload(data: ArrayBufferView, type = this.desc.type, mipmaps = false): void {
    const { gl } = this.ctx;
    gl.bindTexture(gl.TEXTURE_2D, this.handle);
    gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
    gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, 0, this.width, this.height, this.desc.format, type, data);
    if (mipmaps) gl.generateMipmap(gl.TEXTURE_2D);
    gl.bindTexture(gl.TEXTURE_2D, null);
  }

  /** Reallocates at a new size (for render targets that follow the canvas). */
  resize(width: number, height: number): void {
    if (width === this.width && height === this.height) return;
    const { gl } = this.ctx;
    this.width = width;
    this.height = height;
    gl.bindTexture(gl.TEXTURE_2D, this.handle);
    gl.texImage2D(gl.TEXTURE_2D, 0, this.desc.internalFormat, width, height, 0, this.desc.format, this.desc.type, null);
    gl.bindTexture(gl.TEXTURE_2D, null);
  }

  dispose(): void {
    if (!this.handle) return;
    this.ctx.gl.deleteTexture(this.handle);
    this.handle = null;
    this.ctx.resources.remove('texture');
  }
}
