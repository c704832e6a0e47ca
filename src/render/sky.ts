import type { GLContext } from '../gl/context.ts';
import { GLBuffer } from '../gl/buffer.ts';
import { Framebuffer } from '../gl/framebuffer.ts';
import { readPixelsNow } from '../gl/readback.ts';
import { FullscreenTriangle } from '../gl/fullscreen.ts';
import { Program } from '../gl/program.ts';
import type { PassState } from '../gl/state.ts';
import { Texture2D } from '../gl/texture.ts';
import { TextureCube } from '../gl/texture-cube.ts';
import { VertexArray } from '../gl/vertex-array.ts';
import type { Scene } from '../world/scene.ts';
import { CHUNKS, SHADERS } from '../shaders.ts';
import { BASE_EXPOSURE, type MeterSky } from './exposure.ts';

/**
 * The sky: baked once at start-up from sky-color.glsl into three textures, so that per frame
 * each use costs one cheap tap:
 * - `cube`: linear radiance, a small cube map with mips, for the boat's sky light (it faces
 *   every way): read at SKY_LIGHT_LOD, 2×2 texels a face, it is the sky averaged over tens of
 *   degrees, as the light a surface gathers from it is, not the cloud edge it happens to face;
 * - `dome`: linear radiance of the upper hemisphere in one 2-D texture (sky-dome.glsl), for the
 *   sea's reflections and haze, which only ever look up;
 * - `display`: the sky tone-mapped to RGBA8 at BASE_EXPOSURE, a cube map, drawn each frame
 *   around the camera (sky.frag takes it to the frame's exposure);
 * - `meter`: a small copy of the dome on the CPU, for metering the exposure (exposure.ts).
 */
/** The CPU's copy of the dome for metering: texels a side (a few degrees each). */
const METER_SKY_SIZE = 48;
/**
 * Each scene's copy, read once: the sky is a function of the scene alone, so a restored
 * context (which builds the renderer anew) takes the copy it had instead of reading again.
 */
const meterSkies = new WeakMap<Scene, MeterSky>();

/** The sky-light cube's faces (texels a side), and the mip level the boat reads (2×2 a face). */
const SKY_LIGHT_FACE = 32;
export const SKY_LIGHT_LOD = Math.log2(SKY_LIGHT_FACE) - 1;

/** At the far plane, after the opaque scene: only where nothing else was drawn. */
const SKY_PASS: PassState = { depth: 'lequal', depthWrite: false };

export class SkyRenderer {
  readonly cube: TextureCube;
  readonly dome: Texture2D;
  readonly meter: MeterSky;
  private readonly display: TextureCube;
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
      size: SKY_LIGHT_FACE,
      internalFormat: half ? gl.RGBA16F : gl.RGBA8,
      format: gl.RGBA,
      type: half ? gl.HALF_FLOAT : gl.UNSIGNED_BYTE,
      mipmaps: true,
    });
    this.display = new TextureCube(ctx, { size: faceSize, internalFormat: gl.RGBA8, format: gl.RGBA, type: gl.UNSIGNED_BYTE });
    // Twice the face size across: about 0.2° a texel at the horizon at 'low'.
    this.dome = new Texture2D(ctx, {
      width: 2 * faceSize,
      height: 2 * faceSize,
      internalFormat: half ? gl.RGBA16F : gl.RGBA8,
      format: gl.RGBA,
      type: half ? gl.HALF_FLOAT : gl.UNSIGNED_BYTE,
    });
    this.bake(scene, this.cube, { DOME: 0, DISPLAY: 0 });
    gl.bindTexture(gl.TEXTURE_CUBE_MAP, this.cube.handle);
    gl.generateMipmap(gl.TEXTURE_CUBE_MAP);
    gl.bindTexture(gl.TEXTURE_CUBE_MAP, null);
    this.bake(scene, this.display, { DOME: 0, DISPLAY: 1 });
    this.bake(scene, this.dome, { DOME: 1, DISPLAY: 0 });
    this.meter = meterSkies.get(scene) ?? this.bakeMeterSky(scene, half);
    meterSkies.set(scene, this.meter);

    this.program = new Program(ctx, { vert: SHADERS.skyVert, frag: SHADERS.skyFrag, chunks: CHUNKS });
    this.vbo = new GLBuffer(ctx, { target: gl.ARRAY_BUFFER, data: cubeTriangles() });
    this.vao = new VertexArray(ctx, [{ location: 0, buffer: this.vbo, size: 3 }]);
  }

  private bake(scene: Scene, target: TextureCube | Texture2D, defines: { DOME: 0 | 1; DISPLAY: 0 | 1 }): void {
    const program = new Program(this.ctx, { vert: SHADERS.fullscreenVert, frag: SHADERS.skyBakeFrag, chunks: CHUNKS, defines });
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
        .vec2('uSeedOffset', scene.seedOffset[0], scene.seedOffset[1])
        .float('uExposure', BASE_EXPOSURE);
      const state = this.ctx.state;
      if (target instanceof Texture2D) {
        fb.attach([target]);
        state.apply({ target: fb, depth: false });
        tri.draw();
      } else {
        for (let face = 0; face < 6; face++) {
          fb.attachCubeFace(target, face);
          state.apply({ target: fb, depth: false });
          program.int('uFace', face);
          tri.draw();
        }
      }
    } finally {
      tri.dispose();
      fb.dispose();
      program.dispose();
    }
  }

  /** The dome baked small and read back, once a scene, at start-up: the only read-back of the sky. */
  private bakeMeterSky(scene: Scene, half: boolean): MeterSky {
    const { gl } = this.ctx;
    const n = METER_SKY_SIZE;
    const tex = new Texture2D(this.ctx, {
      width: n,
      height: n,
      internalFormat: half ? gl.RGBA16F : gl.RGBA8,
      format: gl.RGBA,
      type: half ? gl.HALF_FLOAT : gl.UNSIGNED_BYTE,
    });
    const fb = new Framebuffer(this.ctx, 'metering sky');
    try {
      this.bake(scene, tex, { DOME: 1, DISPLAY: 0 });
      fb.attach([tex]);
      const texels = readPixelsNow(this.ctx, fb, n, n, half ? new Float32Array(4 * n * n) : new Uint8Array(4 * n * n));
      const rgb = new Float32Array(3 * n * n);
      const scale = half ? 1 : 1 / 255;
      for (let k = 0; k < n * n; k++) for (let c = 0; c < 3; c++) rgb[3 * k + c] = texels[4 * k + c]! * scale;
      return { size: n, rgb };
    } finally {
      fb.dispose();
      tex.dispose();
    }
  }

  /**
   * Draws the sky at the far plane after the opaque scene: with the depth test LEQUAL and no
   * depth writes it shades only the pixels nothing else covered.
   */
  draw(viewRotProj: Float32Array, exposure: number): void {
    const { gl } = this.ctx;
    this.ctx.state.apply(SKY_PASS);
    this.program.use();
    this.program.mat4('uViewRotProj', viewRotProj);
    this.program.float('uExposureRatio', exposure / BASE_EXPOSURE);
    this.program.texture('uSkyDisplay', gl.TEXTURE_CUBE_MAP, this.display.handle);
    this.vao.bind();
    gl.drawArrays(gl.TRIANGLES, 0, 36);
  }

  dispose(): void {
    this.program.dispose();
    this.vao.dispose();
    this.vbo.dispose();
    this.cube.dispose();
    this.display.dispose();
    this.dome.dispose();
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
