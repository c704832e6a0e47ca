import type { GLContext } from '../gl/context.ts';
import { GLBuffer } from '../gl/buffer.ts';
import { Program } from '../gl/program.ts';
import type { PassState } from '../gl/state.ts';
import { Texture2D } from '../gl/texture.ts';
import { VertexArray } from '../gl/vertex-array.ts';
import * as mat4 from '../math/mat4.ts';
import type { DrawnWakeView, WaterSurface } from '../sim/surface.ts';
import type { QualityProfile } from '../options.ts';
import type { View } from '../world/camera.ts';
import { HAZE_M, WATER_COLOR, type Scene } from '../world/scene.ts';
import { makeDetailTexels } from './detail-texture.ts';
import { WHITECAP_RAMP, whitecapThreshold, type WindSea } from '../sea/wind-sea.ts';
import { WindSeaTextures } from './wind-sea-textures.ts';
import { vertexSlopeCascades } from './wind-sea-shading.ts';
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
/** The wake's bound on the surface height (m), before the wind sea's is added. */
const WAKE_MAX_M = 1.5;

/**
 * The shortest wave (m) the sea grid draws as geometry: 4 of its finest spacings, and never
 * under 4 m (8 m at 'low', 4 m above it). Between two vertices a piecewise-linear surface
 * then misses at most 1 − cos(π/4) ≈ 29 % of such a wave's amplitude, a few millimetres for
 * the short waves' amplitudes (seaHeightAt against the drawn surface is measured in
 * tests/browser/wind-sea.spec.ts); longer waves come closer. Shorter waves only shade. Fewer
 * would leave the height without the waves that set its period and the boat's roll (at 16 m,
 * wind 8's zero up-crossing period came out 20 % long and the roll half of what it is).
 */
export function geoWavelengthM(profile: QualityProfile): number {
  const cfg = seaGridConfig(profile.seaPatchWind);
  return Math.max(4, (4 * cfg.leafSizeM) / cfg.patch);
}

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
  private readonly windSea: WindSea;
  private readonly seaTextures: WindSeaTextures;
  private readonly cascadeUniform = new Float32Array(16);
  private readonly sumUniform = new Float32Array(4);

  private readonly debugSurface: number;

  /** `debugSurface`: 0 the sea; 1 or 2 its positions (debug=surface-xz, surface-y: src/types.ts). */
  constructor(ctx: GLContext, scene: Scene, profile: QualityProfile, seed: number, windSea: WindSea, debugSurface = 0) {
    this.debugSurface = debugSurface;
    this.ctx = ctx;
    this.windSea = windSea;
    const { gl } = ctx;
    this.cfg = seaGridConfig(windSea.active ? profile.seaPatchWind : profile.seaPatch);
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
    // Cascades 0…v−1 shade per vertex, v…sumFrom−1 with a tap each per fragment (none from
    // wind 4 up), and the finest one or two in one tap of their sum.
    const vertexCascades = vertexSlopeCascades(windSea, this.cfg);
    this.seaTextures = new WindSeaTextures(ctx, windSea, Math.max(vertexCascades, windSea.cascades.length - 2));
    this.program = new Program(ctx, { vert: SHADERS.seaVert, frag: SHADERS.seaFrag, chunks: CHUNKS, defines: { WIND_SEA: windSea.active ? 1 : 0, MAX_SPLIT_NODES: this.cfg.maxSplitNodes, DEBUG_SURFACE: debugSurface } });
    const p = this.program.use();
    const leafSpacing = this.cfg.leafSizeM / n;
    // A vertex at distance d lies on a level whose spacing is about d / (morph start × range
    // factor × leaf size) leaf spacings (sea-grid.ts): the finest that level can be.
    p.vec2('uLod', leafSpacing, leafSpacing / (this.cfg.morphStart * this.cfg.rangeFactor * this.cfg.leafSizeM))
      .int('uVertexCascades', vertexCascades)
      .float('uSeaTopLod', Math.log2(windSea.cascades[0]?.n ?? 1))
      .int('uCascades', this.seaTextures.sumFrom)
      .int('uGeoCascades', windSea.cascades.filter((c) => c.geometry).length)
      .vec2('uWhitecap', whitecapThreshold(windSea.spec.windMps), whitecapThreshold(windSea.spec.windMps) + WHITECAP_RAMP);
    p.float('uPatch', n)
      .vec2('uMorph', this.cfg.morphStart, this.cfg.rangeFactor * this.cfg.leafSizeM)
      .int('uLevels', this.cfg.levels)
      .vec3v('uSunDir', scene.sunDir)
      .vec3v('uSunColor', scene.sunColor)
      .vec3('uWaterColor', WATER_COLOR[0], WATER_COLOR[1], WATER_COLOR[2])
      .float('uDetailTileM', DETAIL_TILE_M)
      .float('uHazeM', HAZE_M)
      .float('uFoamThreshold', 0.12);
  }

  /** Chooses the grid's nodes for this view (CPU; no GL), bounding the surface as it is now. */
  select(view: View): void {
    this.cfg.maxWaveM = WAKE_MAX_M + this.windSea.maxHeight;
    this.cfg.maxShiftM = this.windSea.maxShift;
    mat4.frustumPlanes(this.planes, view.viewProj);
    selectSea(this.cfg, { eye: view.eye, dir: view.dir, planes: this.planes }, this.selection);
  }

  draw(view: View, surface: WaterSurface, drawn: DrawnWakeView | null, skyDome: WebGLTexture | null, timeS: number, exposure: number): void {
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
    // The wind sea's uploads first: they bind textures of their own.
    if (this.windSea.active) this.seaTextures.update(this.windSea);
    this.ctx.state.apply(SEA_PASS);
    const p = this.program.use();
    p.mat4('uViewProjRel', this.viewProjRel)
      .vec3v('uEyeRel', this.eyeRel)
      .vec2('uSimOffset', d.originX - ox, d.originZ - oz)
      .float('uSimCell', d.cellSizeM)
      .float('uSimSize', d.size)
      .float('uSimEdgeCells', d.edgeCells)
      .float('uTime', timeS)
      .float('uExposure', exposure)
      .texture('uSurface', gl.TEXTURE_2D, surface.texture)
      .texture('uFarSurface', gl.TEXTURE_2D, d.far ? d.far.texture : surface.texture)
      .float('uFarOn', d.far ? 1 : 0)
      .vec2('uFarOffset', d.far ? d.far.originX - ox : 0, d.far ? d.far.originZ - oz : 0)
      .float('uFarCell', d.far ? d.far.cellSizeM : 1)
      .float('uFarSize', d.far ? d.far.size : 1)
      .float('uFarEdgeCells', d.far ? d.far.edgeCells : 1)
      .texture('uDetail', gl.TEXTURE_2D, this.detail.handle)
      .texture('uSkyDome', gl.TEXTURE_2D, skyDome);
    if (this.debugSurface) p.vec2('uOriginMod', ((ox % 256) + 256) % 256, ((oz % 256) + 256) % 256);
    if (this.windSea.active) {
      // Each tile's texel (0,0) centre lies at world (0, 0): the origin's place in the tile, in doubles.
      const k = this.cascadeUniform;
      const cascades = this.windSea.cascades;
      for (let i = 0; i < cascades.length; i++) {
        const c = cascades[i]!;
        const half = 0.5 / c.n;
        k[i * 4] = (((ox / c.tileM) % 1) + 1) % 1 + half;
        k[i * 4 + 1] = (((oz / c.tileM) % 1) + 1) % 1 + half;
        k[i * 4 + 2] = 1 / c.tileM;
        // One level finer than the vertex spacing: geometry waves are ≥ 4 spacings long.
        k[i * 4 + 3] = Math.log2(c.cellM) + 1;
      }
      // The sum's tile is its first cascade's, its texel (0,0) centre at world (0, 0) too.
      const sumTile = cascades[this.seaTextures.sumFrom]!.tileM;
      const sumHalf = 0.5 / this.seaTextures.sum!.width;
      const u = this.sumUniform;
      u[0] = (((ox / sumTile) % 1) + 1) % 1 + sumHalf;
      u[1] = (((oz / sumTile) % 1) + 1) % 1 + sumHalf;
      u[2] = 1 / sumTile;
      p.texture('uWakeFine', gl.TEXTURE_2D, drawn ? drawn.fine : null)
        .texture('uWakeCoarse', gl.TEXTURE_2D, drawn ? drawn.coarse : null)
        .float('uWakeBlend', drawn ? drawn.blend : 0);
      p.vec4v('uCascade', k)
        .texture('uSeaDisp', gl.TEXTURE_2D_ARRAY, this.seaTextures.disp!.handle)
        .texture('uSeaSlope', gl.TEXTURE_2D_ARRAY, this.seaTextures.slope!.handle)
        .vec4v('uSum', u)
        .vec2('uSumRange', this.seaTextures.sumRange[0]!, this.seaTextures.sumRange[1]!)
        .texture('uSeaSum', gl.TEXTURE_2D, this.seaTextures.sum!.handle);
    }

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
    this.seaTextures.dispose();
  }
}
