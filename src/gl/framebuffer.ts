import { FramebufferError } from '../errors.ts';
import type { GLContext } from './context.ts';
import { formatName, type Texture2D } from './texture.ts';
import type { TextureCube } from './texture-cube.ts';
import type { TextureArray } from './texture-array.ts';

/**
 * A framebuffer over textures. It checks its own completeness and names the formats when the
 * driver refuses them (docs/conventions.md, 8).
 */
export class Framebuffer {
  handle: WebGLFramebuffer | null;
  width = 0;
  height = 0;
  private readonly ctx: GLContext;
  private readonly label: string;

  constructor(ctx: GLContext, label: string, colors: readonly Texture2D[] = [], depth?: Texture2D) {
    this.ctx = ctx;
    this.label = label;
    this.handle = ctx.gl.createFramebuffer();
    ctx.resources.add('framebuffer');
    if (colors.length || depth) this.attach(colors, depth);
  }

  /** (Re)attaches 2-D textures and checks completeness. */
  attach(colors: readonly Texture2D[], depth?: Texture2D): void {
    const { gl } = this.ctx;
    gl.bindFramebuffer(gl.FRAMEBUFFER, this.handle);
    const buffers: number[] = [];
    colors.forEach((t, i) => {
      gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0 + i, gl.TEXTURE_2D, t.handle, 0);
      buffers.push(gl.COLOR_ATTACHMENT0 + i);
    });
    if (depth) gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.TEXTURE_2D, depth.handle, 0);
    gl.drawBuffers(buffers.length ? buffers : [gl.NONE]);
    const first = colors[0] ?? depth;
    this.width = first ? first.width : 0;
    this.height = first ? first.height : 0;
    const formats = [...colors.map((t) => formatName(gl, t.desc.internalFormat)), ...(depth ? [formatName(gl, depth.desc.internalFormat)] : [])];
    this.check(formats.join(' + '));
  }

  /** Attaches every layer of a texture array, layer i as colour attachment i (one pass writes all). */
  attachLayers(array: TextureArray): void {
    const { gl } = this.ctx;
    gl.bindFramebuffer(gl.FRAMEBUFFER, this.handle);
    const buffers: number[] = [];
    for (let i = 0; i < array.desc.layers; i++) {
      gl.framebufferTextureLayer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0 + i, array.handle, 0, i);
      buffers.push(gl.COLOR_ATTACHMENT0 + i);
    }
    gl.drawBuffers(buffers);
    this.width = array.desc.width;
    this.height = array.desc.height;
    this.check(`${formatName(gl, array.desc.internalFormat)} × ${array.desc.layers} layers`);
  }

  /** Attaches one face of a cube map as colour attachment 0 (for rendering the sky into it). */
  attachCubeFace(cube: TextureCube, face: number, level = 0): void {
    const { gl } = this.ctx;
    gl.bindFramebuffer(gl.FRAMEBUFFER, this.handle);
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_CUBE_MAP_POSITIVE_X + face, cube.handle, level);
    gl.drawBuffers([gl.COLOR_ATTACHMENT0]);
    this.width = this.height = cube.desc.size >> level;
    this.check(`${formatName(gl, cube.desc.internalFormat)} cube face ${face}`);
  }

  private check(formats: string): void {
    const { gl } = this.ctx;
    const status = gl.checkFramebufferStatus(gl.FRAMEBUFFER);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    this.ctx.state.forget();
    if (status !== gl.FRAMEBUFFER_COMPLETE) {
      const why: Record<number, string> = {
        [gl.FRAMEBUFFER_INCOMPLETE_ATTACHMENT]: 'an attachment is incomplete',
        [gl.FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT]: 'it has no attachment',
        [gl.FRAMEBUFFER_INCOMPLETE_DIMENSIONS]: 'its attachments differ in size',
        [gl.FRAMEBUFFER_UNSUPPORTED]: 'this browser cannot render to that format',
        [gl.FRAMEBUFFER_INCOMPLETE_MULTISAMPLE]: 'its attachments differ in samples',
      };
      throw new FramebufferError(
        `The ${this.label} render target (${formats}) is incomplete: ${why[status] ?? `status 0x${status.toString(16)}`}.`,
      );
    }
  }

  dispose(): void {
    if (!this.handle) return;
    this.ctx.gl.deleteFramebuffer(this.handle);
    this.handle = null;
    this.ctx.resources.remove('framebuffer');
  }
}
