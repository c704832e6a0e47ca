import type { GLContext } from './context.ts';
import type { GLBuffer } from './buffer.ts';

export interface AttributeDescriptor {
  readonly location: number;
  readonly buffer: GLBuffer;
  /** Components per vertex (1–4). */
  readonly size: number;
  /** gl.FLOAT unless given. */
  readonly type?: number;
  readonly normalized?: boolean;
  readonly strideBytes?: number;
  readonly offsetBytes?: number;
  /** 1 for per-instance attributes. */
  readonly divisor?: number;
  /** Integer attribute (vertexAttribIPointer). */
  readonly integer?: boolean;
}

/** A vertex array object: attribute layout and, optionally, an index buffer. */
export class VertexArray {
  handle: WebGLVertexArrayObject | null;
  private readonly ctx: GLContext;

  constructor(ctx: GLContext, attributes: readonly AttributeDescriptor[], indices?: GLBuffer) {
    this.ctx = ctx;
    const { gl } = ctx;
    this.handle = gl.createVertexArray();
    ctx.resources.add('vertexArray');
    gl.bindVertexArray(this.handle);
    for (const a of attributes) {
      gl.bindBuffer(gl.ARRAY_BUFFER, a.buffer.handle);
      gl.enableVertexAttribArray(a.location);
      if (a.integer) {
        gl.vertexAttribIPointer(a.location, a.size, a.type ?? gl.INT, a.strideBytes ?? 0, a.offsetBytes ?? 0);
      } else {
        gl.vertexAttribPointer(a.location, a.size, a.type ?? gl.FLOAT, a.normalized ?? false, a.strideBytes ?? 0, a.offsetBytes ?? 0);
      }
      if (a.divisor) gl.vertexAttribDivisor(a.location, a.divisor);
    }
    if (indices) gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, indices.handle);
    gl.bindVertexArray(null);
    gl.bindBuffer(gl.ARRAY_BUFFER, null);
  }

  bind(): void {
    this.ctx.gl.bindVertexArray(this.handle);
  }

  dispose(): void {
    if (!this.handle) return;
    this.ctx.gl.deleteVertexArray(this.handle);
    this.handle = null;
    this.ctx.resources.remove('vertexArray');
  }
}
