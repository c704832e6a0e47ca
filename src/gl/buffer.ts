import type { GLContext } from './context.ts';

export interface BufferDescriptor {
  /** gl.ARRAY_BUFFER or gl.ELEMENT_ARRAY_BUFFER. */
  readonly target: number;
  readonly data: ArrayBufferView | number;
  /** gl.STATIC_DRAW unless the contents change per frame. */
  readonly usage?: number;
}

/** A vertex or index buffer. */
export class GLBuffer {
  handle: WebGLBuffer | null;
  readonly target: number;
  byteLength: number;
  private readonly ctx: GLContext;

  constructor(ctx: GLContext, desc: BufferDescriptor) {
    this.ctx = ctx;
    const { gl } = ctx;
    this.target = desc.target;
    this.handle = gl.createBuffer();
    ctx.resources.add('buffer');
    gl.bindBuffer(desc.target, this.handle);
    if (typeof desc.data === 'number') gl.bufferData(desc.target, desc.data, desc.usage ?? gl.STATIC_DRAW);
    else gl.bufferData(desc.target, desc.data, desc.usage ?? gl.STATIC_DRAW);
    this.byteLength = typeof desc.data === 'number' ? desc.data : desc.data.byteLength;
    // An ELEMENT_ARRAY_BUFFER binding belongs to the bound vertex array; leave neither bound.
    if (desc.target !== gl.ELEMENT_ARRAY_BUFFER) gl.bindBuffer(desc.target, null);
  }

  /** Replaces part of the contents (bytes from `dstByteOffset`). */
  write(data: ArrayBufferView, dstByteOffset = 0, srcOffset = 0, length?: number): void {
    const { gl } = this.ctx;
    gl.bindBuffer(this.target, this.handle);
    if (length === undefined) gl.bufferSubData(this.target, dstByteOffset, data, srcOffset);
    else gl.bufferSubData(this.target, dstByteOffset, data, srcOffset, length);
    if (this.target !== gl.ELEMENT_ARRAY_BUFFER) gl.bindBuffer(this.target, null);
  }

  dispose(): void {
    if (!this.handle) return;
    this.ctx.gl.deleteBuffer(this.handle);
    this.handle = null;
    this.ctx.resources.remove('buffer');
  }
}
