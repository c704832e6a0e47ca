import { SKY_LIGHT_LOD } from './sky.ts';
import type { GLContext } from '../gl/context.ts';
import type { PassState } from '../gl/state.ts';
import type { BoatPose } from '../world/world.ts';
import { GLBuffer } from '../gl/buffer.ts';
import { Program } from '../gl/program.ts';
import { Texture2D } from '../gl/texture.ts';
import { VertexArray } from '../gl/vertex-array.ts';
import * as mat4 from '../math/mat4.ts';
import type { ObjMesh } from '../model/obj.ts';
import { findParts, PART, type BoatParts, type Part } from '../model/parts.ts';
import { sheerPlane } from '../model/sheer-plane.ts';
import type { Scene } from '../world/scene.ts';
import { makeMetalTexels, makeWoodTexels } from './boat-textures.ts';
import { CHUNKS, SHADERS } from '../shaders.ts';

/** How each named group is lit and textured: the report's "different strength per part". */
interface PartStyle {
  color: [number, number, number];
  /** Diffuse strength, specular strength, shininess. */
  material: [number, number, number];
  texture: 'wood' | 'metal';
  texScale: [number, number];
  /** Thin parts are seen from both sides; the hull's two skins cull each other's back faces. */
  twoSided: boolean;
}

const WOOD = 'wood' as const;
const METAL = 'metal' as const;
export const PART_STYLES: Record<Exclude<Part, typeof PART.clipPlane>, PartStyle> = {
  [PART.outerHull]: { color: [0.035, 0.09, 0.22], material: [0.9, 0.35, 60], texture: WOOD, texScale: [1, 1.6], twoSided: false },
  [PART.innerHull]: { color: [0.52, 0.3, 0.13], material: [0.85, 0.15, 24], texture: WOOD, texScale: [1, 1.6], twoSided: false },
  [PART.trim]: { color: [0.8, 0.77, 0.7], material: [0.9, 0.25, 40], texture: WOOD, texScale: [2, 2], twoSided: true },
  [PART.motor]: { color: [0.05, 0.05, 0.055], material: [0.8, 0.9, 90], texture: METAL, texScale: [1, 1], twoSided: false },
  [PART.tiller]: { color: [0.09, 0.09, 0.1], material: [0.8, 0.6, 60], texture: METAL, texScale: [1, 1], twoSided: true },
  [PART.propeller]: { color: [0.6, 0.6, 0.62], material: [0.7, 1.2, 120], texture: METAL, texScale: [1, 1], twoSided: true },
};
/** Groups that are no part: seen from both sides, since nothing says which side is inside. */
const DEFAULT_STYLE: PartStyle = { color: [0.6, 0.6, 0.6], material: [0.9, 0.2, 30], texture: WOOD, texScale: [1, 1], twoSided: true };

/** The most a motor turns either way at full rudder (rad). */
export const MOTOR_MAX_ANGLE_RAD = 0.5;

/** The boat's passes: opaque and depth-tested, culled or not by part; the clip plane writes depth only. */
const ONE_SIDED: PassState = { cull: true };
const TWO_SIDED: PassState = {};
const DEPTH_ONLY: PassState = { colorWrite: false };

/**
 * The boat: every group of the OBJ in one vertex buffer and one index buffer, as the parser
 * made them (shared vertices are shaded once), drawn group by group and styled and moved by the
 * part each group is (model/parts.ts); groups that are no part ride with the hull. The motor and
 * tiller turn about the motor's mount on the transom; the propeller spins about its shaft behind
 * them; the clip plane is drawn last writing depth only, so the sea is never drawn inside the
 * hull. A model without one gets a plane made from its hull's sheer (model/sheer-plane.ts).
 */
export class BoatRenderer {
  readonly mesh: ObjMesh;
  /** Which group is which part, and which parts the model lacks. */
  readonly parts: BoatParts;
  /** Index ranges drawn depth-only: the model's clip plane, or the one made for it. */
  private readonly clipRanges: { first: number; count: number }[] = [];
  private readonly ctx: GLContext;
  private readonly program: Program;
  private readonly vbo: GLBuffer;
  private readonly ibo: GLBuffer;
  private readonly indexType: number;
  private readonly indexBytes: number;
  private readonly vao: VertexArray;
  private readonly wood: Texture2D;
  private readonly metal: Texture2D;
  /** Steering axis (vertical) through (x, z) in the boat's frame; the propeller shaft along z through (x, y). */
  readonly motorPivot: [number, number];
  readonly propAxis: [number, number];
  private readonly boatM = mat4.create();
  private readonly motorM = mat4.create();
  private readonly propM = mat4.create();
  private readonly partM = mat4.create();
  private readonly tmp = mat4.create();
  private readonly normal3 = new Float32Array(9);
  private readonly v3 = new Float32Array(3);

  constructor(ctx: GLContext, scene: Scene, mesh: ObjMesh, seed: number) {
    this.ctx = ctx;
    this.mesh = mesh;
    const { gl } = ctx;
    const parts = (this.parts = findParts(mesh));
    mesh.groups.forEach((g, i) => {
      if (parts.ofGroup[i] === PART.clipPlane) this.clipRanges.push(g);
    });
    let { vertices, indices } = mesh;
    const made = this.clipRanges.length === 0 ? sheerPlane(mesh, parts.hullGroups) : null;
    if (made) {
      // Appended after the model's own, so the model's ranges keep their places.
      const base = mesh.vertexCount;
      const total = base + made.vertices.length / 8;
      vertices = new Float32Array(vertices.length + made.vertices.length);
      vertices.set(mesh.vertices);
      vertices.set(made.vertices, mesh.vertices.length);
      indices = total <= 0x10000 ? new Uint16Array(indices.length + made.indices.length) : new Uint32Array(indices.length + made.indices.length);
      indices.set(mesh.indices);
      for (let k = 0; k < made.indices.length; k++) indices[mesh.indices.length + k] = base + made.indices[k];
      this.clipRanges.push({ first: mesh.indices.length, count: made.indices.length });
    }
    this.vbo = new GLBuffer(ctx, { target: gl.ARRAY_BUFFER, data: vertices });
    this.ibo = new GLBuffer(ctx, { target: gl.ELEMENT_ARRAY_BUFFER, data: indices });
    this.indexType = indices instanceof Uint16Array ? gl.UNSIGNED_SHORT : gl.UNSIGNED_INT;
    this.indexBytes = indices.BYTES_PER_ELEMENT;
    const stride = 32;
    this.vao = new VertexArray(
      ctx,
      [
        { location: 0, buffer: this.vbo, size: 3, strideBytes: stride, offsetBytes: 0 },
        { location: 1, buffer: this.vbo, size: 3, strideBytes: stride, offsetBytes: 12 },
        { location: 2, buffer: this.vbo, size: 2, strideBytes: stride, offsetBytes: 24 },
      ],
      this.ibo,
    );
    const tex = (data: Uint8Array) =>
      new Texture2D(ctx, { width: 256, height: 256, internalFormat: gl.RGBA8, format: gl.RGBA, type: gl.UNSIGNED_BYTE, wrap: gl.REPEAT, mipmaps: true, data });
    this.wood = tex(makeWoodTexels(256, seed));
    this.metal = tex(makeMetalTexels(256, seed));
    this.program = new Program(ctx, { vert: SHADERS.boatVert, frag: SHADERS.boatFrag, chunks: CHUNKS });
    this.program.use().vec3v('uSunDir', scene.sunDir).vec3v('uSunColor', scene.sunColor);

    // Pivots from the geometry, so another model with the same parts moves right too: the
    // motor steers about the vertical through its bounding box's centre in x and its front
    // (minimum z, the clamp on the transom), or the tiller's where there is no motor; the
    // propeller spins about the z-parallel line through its bounding box's centre.
    const motor = parts.bounds(PART.motor) ?? parts.bounds(PART.tiller);
    this.motorPivot = motor ? [(motor.min[0] + motor.max[0]) / 2, motor.min[2]] : [0, 0];
    const prop = parts.bounds(PART.propeller);
    this.propAxis = prop ? [(prop.min[0] + prop.max[0]) / 2, (prop.min[1] + prop.max[1]) / 2] : [0, 0];
  }

  /**
   * Draws the boat for a view whose eye is at `eye` (world, doubles) with `viewProjRel` the
   * view-projection for eye-relative positions. Leaves depth written, colour untouched by the
   * clip plane.
   */
  draw(pose: BoatPose, eye: ArrayLike<number>, viewProjRel: Float32Array, sky: WebGLTexture | null, exposure: number): void {
    const { gl } = this.ctx;
    const M = this.boatM;
    mat4.fromTranslation(M, this.vec(pose.x - eye[0], pose.heaveM - eye[1], pose.z - eye[2]));
    mat4.rotateY(M, M, pose.headingRad);
    mat4.rotateX(M, M, pose.trimRad);
    mat4.rotateZ(M, M, -pose.rollRad);
    // Motor: about the vertical through its mount. A positive rudder (turn right) swings the
    // propeller to starboard, so the thrust pushes the stern to port and the bow to starboard.
    const [mx, mz] = this.motorPivot;
    mat4.fromTranslation(this.tmp, this.vec(mx, 0, mz));
    mat4.rotateY(this.tmp, this.tmp, pose.rudder * MOTOR_MAX_ANGLE_RAD);
    mat4.translate(this.tmp, this.tmp, this.vec(-mx, 0, -mz));
    mat4.multiply(this.motorM, M, this.tmp);
    const [px, py] = this.propAxis;
    mat4.fromTranslation(this.tmp, this.vec(px, py, 0));
    mat4.rotateZ(this.tmp, this.tmp, pose.propellerRad);
    mat4.translate(this.tmp, this.tmp, this.vec(-px, -py, 0));
    mat4.multiply(this.propM, this.motorM, this.tmp);

    const p = this.program.use();
    p.mat4('uViewProj', viewProjRel).texture('uSky', gl.TEXTURE_CUBE_MAP, sky).float('uSkyLod', SKY_LIGHT_LOD).float('uExposure', exposure);
    this.vao.bind();
    const state = this.ctx.state;
    const { groups } = this.mesh;
    for (let i = 0; i < groups.length; i++) {
      const part = this.parts.ofGroup[i];
      if (part === PART.clipPlane) continue;
      const g = groups[i];
      const model = part === PART.motor || part === PART.tiller ? this.motorM : part === PART.propeller ? this.propM : M;
      const style = part === null ? DEFAULT_STYLE : PART_STYLES[part];
      this.setModel(model);
      p.vec3('uColor', style.color[0], style.color[1], style.color[2])
        .vec3('uMaterial', style.material[0], style.material[1], style.material[2])
        .vec2('uTexScale', style.texScale[0], style.texScale[1])
        .texture('uTex', gl.TEXTURE_2D, style.texture === 'wood' ? this.wood.handle : this.metal.handle);
      state.apply(style.twoSided ? TWO_SIDED : ONE_SIDED);
      gl.drawElements(gl.TRIANGLES, g.count, this.indexType, g.first * this.indexBytes);
    }
    if (this.clipRanges.length > 0) {
      // Depth only: the plane over the hull's opening hides whatever lies below it — the sea
      // inside the hull — and shows nothing itself.
      this.setModel(M);
      state.apply(DEPTH_ONLY);
      for (const c of this.clipRanges) gl.drawElements(gl.TRIANGLES, c.count, this.indexType, c.first * this.indexBytes);
    }
    gl.bindVertexArray(null);
  }

  private vec(x: number, y: number, z: number): Float32Array {
    this.v3[0] = x;
    this.v3[1] = y;
    this.v3[2] = z;
    return this.v3;
  }

  private setModel(m: Float32Array): void {
    mat4.copy(this.partM, m);
    mat4.normalMatrix3(this.normal3, m);
    this.program.mat4('uModel', this.partM).mat3('uNormalMat', this.normal3);
  }

  dispose(): void {
    this.program.dispose();
    this.vao.dispose();
    this.vbo.dispose();
    this.ibo.dispose();
    this.wood.dispose();
    this.metal.dispose();
  }
}
