import type { GLContext } from './context.ts';

export interface TextureCubeDescriptor {
  /** Width and height of each face. */
  readonly size: number;
  readonly internalFormat: number;
  readonly format: number;
  readonly type: number;
  readonly mipmaps?: boolean;
}

/** A cube map; faces are filled by rendering into them (see Framebuffer.attachCubeFace). */
export class TextureCube {
  handle: WebGLTexture | null;
  readonly desc: TextureCubeDescriptor;
  private readonly ctx: GLContext;

  constructor(ctx: GLContext, desc: TextureCubeDescriptor) {
    this.ctx = ctx;
    this.desc = desc;
    const { gl } = ctx;
    this.handle = gl.createTexture();
    ctx.resources.add('texture');
    gl.bindTexture(gl.TEXTURE_CUBE_MAP, this.handle);
    const levels = desc.mipmaps ? Math.floor(Math.log2(desc.size)) + 1 : 1;
    gl.texStorage2D(gl.TEXTURE_CUBE_MAP, levels, desc.internalFormat, desc.size, desc.size);
    gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_MIN_FILTER, desc.mipmaps ? gl.LINEAR_MIPMAP_LINEAR : gl.LINEAR);
    gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_MAG_FILTER, gl.LINEAR);
    gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
    gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
    gl.bindTexture(gl.TEXTURE_CUBE_MAP, null);
  }

  dispose(): void {
    if (!this.handle) return;
    this.ctx.gl.deleteTexture(this.handle);
    this.handle = null;
    this.ctx.resources.remove('texture');
  }
}
