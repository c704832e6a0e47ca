import type { GLContext } from '../gl/context.ts';
import { GLBuffer } from '../gl/buffer.ts';
import { Framebuffer } from '../gl/framebuffer.ts';
import { FullscreenTriangle } from '../gl/fullscreen.ts';
import { Program } from '../gl/program.ts';
import { TextureCube } from '../gl/texture-cube.ts';
import { VertexArray } from '../gl/vertex-array.ts';
import type { Scene } from '../world/scene.ts';
import { CHUNKS, SHADERS } from './shaders.ts';

/**
 * The sky: baked once at start-up into a cube map (six full-screen passes of sky-color.glsl),
 * then drawn each frame as a cube around the camera and kept for the sea's reflections.
 */
export class SkyRenderer {
  readonly cube: TextureCube;
  private readonly ctx: GLContext;
  private readonly program: Program;
  private readonly vbo: GLBuffer;
  private readonly vao: VertexArray;

  constructor(ctx: GLContext, scene: Scene, faceSize: number) {
    this.ctx = ctx;
    const { gl } = ctx;
    // Half-float keeps the sun's disc above 1 for the tone mapper; RGBA8 where that cannot be a
    // render target (the sky then saturates at white, which is still a sky).
    const half = ctx.caps.halfFloatTarget;
    this.cube = new TextureCube(ctx, {
      size: faceSize,
      internalFormat: half ? gl.RGBA16F : gl.RGBA8,
      format: gl.RGBA,
      type: half ? gl.HALF_FLOAT : gl.UNSIGNED_BYTE,
    });
    this.bake(scene);

    this.program = new Program(ctx, { vert: SHADERS.skyVert, frag: SHADERS.skyFrag, chunks: CHUNKS });
    this.vbo = new GLBuffer(ctx, { target: gl.ARRAY_BUFFER, data: cubeTriangles() });
    this.vao = new VertexArray(ctx, [{ location: 0, buffer: this.vbo, size: 3 }]);
  }

  private bake(scene: Scene): void {
    const { gl } = this.ctx;
    const program = new Program(this.ctx, { vert: SHADERS.fullscreenVert, frag: SHADERS.skyBakeFrag, chunks: CHUNKS });
    const fb = new Framebuffer(this.ctx, 'sky cube map');
    const tri = new FullscreenTriangle(this.ctx);
    try {
      program.use();
      program
        .vec3v('uSunDir', scene.sunDir)
        .vec3v('uSunColor', scene.sunColor)
        .vec3v('uZenith', scene.zenith)
        .vec3v('uHorizon', scene.horizon)
        .float('uCloudCover', scene.cloudCover)
        .vec2('uSeedOffset', scene.seedOffset[0], scene.seedOffset[1]);
      gl.disable(gl.DEPTH_TEST);
      gl.disable(gl.BLEND);
      for (let face = 0; face < 6; face++) {
        fb.attachCubeFace(this.cube, face);
        fb.bind();
        program.int('uFace', face);
        tri.draw();
      }
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    } finally {
      tri.dispose();
      fb.dispose();
      program.dispose();
    }
  }

  /** Draws the sky at the far plane; call after the opaque scene, with depth test LEQUAL. */
  draw(viewRotProj: Float32Array): void {
    const { gl } = this.ctx;
    this.program.use();
    this.program.mat4('uViewRotProj', viewRotProj);
    this.program.texture('uSky', gl.TEXTURE_CUBE_MAP, this.cube.handle);
    gl.depthFunc(gl.LEQUAL);
    gl.depthMask(false);
    this.vao.bind();
    gl.drawArrays(gl.TRIANGLES, 0, 36);
    gl.depthMask(true);
    gl.depthFunc(gl.LESS);
  }

  dispose(): void {
    this.program.dispose();
    this.vao.dispose();
    this.vbo.dispose();
    this.cube.dispose();
  }
}

/** A unit cube as 12 triangles facing inward (the camera is inside). */
function cubeTriangles(): Float32Array {
  // Each face: corners in order, wound counter-clockwise as seen from inside.
  const faces = [
    [[1, -1, -1], [1, -1, 1], [1, 1, 1], [1, 1, -1]],
    [[-1, -1, 1], [-1, -1, -1], [-1, 1, -1], [-1, 1, 1]],
    [[-1, 1, -1], [1, 1, -1], [1, 1, 1], [-1, 1, 1]],
    [[-1, -1, 1], [1, -1, 1], [1, -1, -1], [-1, -1, -1]],
    [[1, -1, 1], [-1, -1, 1], [-1, 1, 1], [1, 1, 1]],
    [[-1, -1, -1], [1, -1, -1], [1, 1, -1], [-1, 1, -1]],
  ];
  const out: number[] = [];
  for (const [a, b, c, d] of faces) out.push(...a, ...b, ...c, ...a, ...c, ...d);
  return new Float32Array(out);
}
