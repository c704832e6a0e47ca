import type { GLContext } from '../gl/context.ts';
import { GLBuffer } from '../gl/buffer.ts';
import { Program } from '../gl/program.ts';
import type { PassState } from '../gl/state.ts';
import { Texture2D } from '../gl/texture.ts';
import { VertexArray } from '../gl/vertex-array.ts';
import * as mat4 from '../math/mat4.ts';
import type { WaterSurface } from '../sim/surface.ts';
import type { QualityProfile } from '../options.ts';
import type { View } from '../world/camera.ts';
import type { Scene } from '../world/scene.ts';
import { makeDetailTexels } from './detail-texture.ts';
import { createSelection, patchIndices, seaGridConfig, selectSea, type SeaGridConfig, type SeaSelection } from './sea-grid.ts';
import { CHUNKS, SHADERS } from '../shaders.ts';

const DETAIL_TILE_M = 64;
const DETAIL_SIZE = 256;

/**
 * The sea: one patch mesh made at start-up, drawn as instances where sea-grid.ts selects nodes
 * (one instanced draw), plus the nodes that cross the eye's plane as an index list over a few
 * copies of the patch (one more draw). Displaced by the simulation, shaded in sea.frag.
 */
/** Opaque, depth-tested, both faces: a wave seen from below its crest is still the sea. */
const SEA_PASS: PassState = {};

export class SeaRenderer {
  readonly cfg: SeaGridConfig;
  readonly selection: SeaSelection;
  private readonly ctx: GLContext;
  private readonly program: Program;
  private readonly gridBuffer: GLBuffer;
  private readonly patchIndexBuffer: GLBuffer;
  private readonly splitIndexBuffer: GLBuffer;
  private readonly instanceBuffer: GLBuffer;
  private readonly wholeVao: VertexArray;
  private readonly splitVao: VertexArray;
  private readonly detail: Texture2D;
  private readonly planes = new Float32Array(24);
  private readonly viewRel = mat4.create();
  private readonly viewProjRel = mat4.create();
  private readonly eyeRel = new Float32Array(3);
  private readonly target = new Float32Array(3);
  private readonly up = new Float32Array([0, 1, 0]);
  private readonly patchIndexCount: number;

  constructor(ctx: GLContext, scene: Scene, profile: QualityProfile, seed: number) {
    this.ctx = ctx;
    const { gl } = ctx;
    this.cfg = seaGridConfig(profile.seaPatch);
    this.selection = createSelection(this.cfg);
    const n = this.cfg.patch;
    const row = n + 1;
    const slots = this.cfg.maxSplitNodes;
    const grid = new Float32Array(slots * row * row * 3);
    let k = 0;
    for (let s = 0; s < slots; s++) {
      for (let j = 0; j <= n; j++) {
        for (let i = 0; i <= n; i++) {
          grid[k++] = i;
          grid[k++] = j;
          grid[k++] = s;
        }
      }
    }
    this.gridBuffer = new GLBuffer(ctx, { target: gl.ARRAY_BUFFER, data: grid });
    const indices = patchIndices(n, 1);
    this.patchIndexCount = indices.length;
    this.patchIndexBuffer = new GLBuffer(ctx, { target: gl.ELEMENT_ARRAY_BUFFER, data: indices });
    this.splitIndexBuffer = new GLBuffer(ctx, { target: gl.ELEMENT_ARRAY_BUFFER, data: this.selection.splitIndices.byteLength, usage: gl.DYNAMIC_DRAW });
    this.instanceBuffer = new GLBuffer(ctx, { target: gl.ARRAY_BUFFER, data: this.selection.nodes.byteLength, usage: gl.DYNAMIC_DRAW });
    this.wholeVao = new VertexArray(
      ctx,
      [
        { location: 0, buffer: this.gridBuffer, size: 3 },
        { location: 1, buffer: this.instanceBuffer, size: 4, divisor: 1 },
      ],
      this.patchIndexBuffer,
    );
    this.splitVao = new VertexArray(ctx, [{ location: 0, buffer: this.gridBuffer, size: 3 }], this.splitIndexBuffer);
    this.detail = new Texture2D(ctx, {
      width: DETAIL_SIZE,
      height: DETAIL_SIZE,
      internalFormat: gl.RGBA8,
      format: gl.RGBA,
      type: gl.UNSIGNED_BYTE,
      wrap: gl.REPEAT,
      // The ripples and foam are noise: bilinear in one level is as good as trilinear, at half
      // the taps (software rendering pays per tap).
      mipmaps: 'nearest-level',
      data: makeDetailTexels(DETAIL_SIZE, seed),
    });
    this.program = new Program(ctx, { vert: SHADERS.seaVert, frag: SHADERS.seaFrag, chunks: CHUNKS });
    const p = this.program.use();
    p.float('uPatch', n)
      .vec2('uMorph', this.cfg.morphStart, this.cfg.rangeFactor * this.cfg.leafSizeM)
      .int('uLevels', this.cfg.levels)
      .vec3v('uSunDir', scene.sunDir)
      .vec3v('uSunColor', scene.sunColor)
      .vec3('uWaterColor', 0.006, 0.028, 0.05)
      .float('uDetailTileM', DETAIL_TILE_M)
      .float('uHazeM', 3500)
      .float('uFoamThreshold', 0.12);
  }

  /** Chooses the grid's nodes for this view (CPU; no GL). */
  select(view: View): void {
    mat4.frustumPlanes(this.planes, view.viewProj);
    selectSea(this.cfg, { eye: view.eye, dir: view.dir, planes: this.planes }, this.selection);
  }

  draw(view: View, surface: WaterSurface, skyDome: WebGLTexture | null, timeS: number): void {
    const { gl } = this.ctx;
    const sel = this.selection;
    this.select(view);
    // The view for positions relative to the render origin, built from doubles.
    const ox = sel.originX;
    const oz = sel.originZ;
    this.eyeRel[0] = view.eye[0] - ox;
    this.eyeRel[1] = view.eye[1];
    this.eyeRel[2] = view.eye[2] - oz;
    this.target[0] = this.eyeRel[0] + view.dir[0];
    this.target[1] = this.eyeRel[1] + view.dir[1];
    this.target[2] = this.eyeRel[2] + view.dir[2];
    mat4.lookAt(this.viewRel, this.eyeRel, this.target, this.up);
    mat4.multiply(this.viewProjRel, view.proj, this.viewRel);

    const d = surface;
    this.ctx.state.apply(SEA_PASS);
    const p = this.program.use();
    p.mat4('uViewProjRel', this.viewProjRel)
      .vec3v('uEyeRel', this.eyeRel)
      .vec2('uSimOffset', d.originX - ox, d.originZ - oz)
      .float('uSimCell', d.cellSizeM)
      .float('uSimSize', d.size)
      .float('uSimEdgeCells', d.edgeCells)
      .float('uTime', timeS)
      .texture('uSurface', gl.TEXTURE_2D, surface.texture)
      .texture('uDetail', gl.TEXTURE_2D, this.detail.handle)
      .texture('uSkyDome', gl.TEXTURE_2D, skyDome);

    if (sel.nodeCount > 0) {
      this.instanceBuffer.write(sel.nodes, 0, 0, sel.nodeCount * 4);
      p.int('uSplit', 0);
      this.wholeVao.bind();
      gl.drawElementsInstanced(gl.TRIANGLES, this.patchIndexCount, gl.UNSIGNED_SHORT, 0, sel.nodeCount);
    }
    if (sel.splitIndexCount > 0) {
      p.int('uSplit', 1).vec4v('uSlots', sel.splitNodes);
      // Bound first: an element buffer's binding belongs to the vertex array in use.
      this.splitVao.bind();
      this.splitIndexBuffer.write(sel.splitIndices, 0, 0, sel.splitIndexCount);
      gl.drawElements(gl.TRIANGLES, sel.splitIndexCount, gl.UNSIGNED_SHORT, 0);
    }
    gl.bindVertexArray(null);
  }

  dispose(): void {
    this.program.dispose();
    this.wholeVao.dispose();
    this.splitVao.dispose();
    this.gridBuffer.dispose();
    this.patchIndexBuffer.dispose();
    this.splitIndexBuffer.dispose();
    this.instanceBuffer.dispose();
    this.detail.dispose();
  }
}
