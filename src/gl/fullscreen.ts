import type { GLContext } from './context.ts';
import { VertexArray } from './vertex-array.ts';

/**
 * Draws one triangle that covers the viewport. The vertices come from gl_VertexID in
 * fullscreen.vert, so the vertex array is empty; WebGL2 still wants one bound.
 */
export class FullscreenTriangle {
  private readonly ctx: GLContext;
  private readonly vao: VertexArray;

  constructor(ctx: GLContext) {
    this.ctx = ctx;
    this.vao = new VertexArray(ctx, []);
  }

  draw(): void {
    const { gl } = this.ctx;
    this.vao.bind();
    gl.drawArrays(gl.TRIANGLES, 0, 3);
  }

  dispose(): void {
    this.vao.dispose();
  }
}
