import { ShaderError } from '../errors.ts';
import type { GLContext } from './context.ts';
import { assemble, formatCompileLog, type AssembledSource, type ShaderFile } from './shader-source.ts';

export interface ProgramDescriptor {
  readonly vert: ShaderFile;
  readonly frag: ShaderFile;
  /** Shared chunks that `#include "name"` may pull in, by name. */
  readonly chunks?: Readonly<Record<string, string>>;
  readonly defines?: Readonly<Record<string, string | number>>;
}

/** An active uniform as the program's reflection reports it. */
interface UniformInfo {
  readonly location: WebGLUniformLocation | null;
  /** The GL type (gl.FLOAT_VEC3, gl.SAMPLER_2D, …). */
  readonly type: number;
}

/**
 * A linked program whose uniforms are set through its reflection, with the locations looked up
 * once (docs/architecture.md, "Invariants, and why they hold"). A setter checks the active uniform's
 * type; a name that no source of the program declares throws (a misspelling is not a silent
 * no-op), while one declared but dropped by the compiler as unused is harmlessly ignored.
 * Compile and link errors throw ShaderError naming the file and line, with the source around it.
 */
export class Program {
  handle: WebGLProgram | null;
  private readonly ctx: GLContext;
  private readonly uniforms = new Map<string, UniformInfo>();
  /** Every uniform name the assembled sources declare, active or not. */
  private readonly declared = new Set<string>();
  private readonly label: string;
  private readonly samplerUnits = new Map<string, number>();

  constructor(ctx: GLContext, desc: ProgramDescriptor) {
    this.ctx = ctx;
    const { gl } = ctx;
    const chunks = desc.chunks ?? {};
    const sources: Record<string, string> = { ...chunks, [desc.vert.name]: desc.vert.source, [desc.frag.name]: desc.frag.source };
    this.label = `${desc.vert.name} + ${desc.frag.name}`;
    const vs = compile(gl, gl.VERTEX_SHADER, desc.vert, chunks, desc.defines, sources, this.declared);
    let fs: WebGLShader;
    try {
      fs = compile(gl, gl.FRAGMENT_SHADER, desc.frag, chunks, desc.defines, sources, this.declared);
    } catch (e) {
      gl.deleteShader(vs);
      throw e;
    }
    const program = gl.createProgram();
    gl.attachShader(program, vs);
    gl.attachShader(program, fs);
    gl.linkProgram(program);
    // Shaders can go once linked; the program keeps what it needs.
    gl.deleteShader(vs);
    gl.deleteShader(fs);
    if (!gl.getProgramParameter(program, gl.LINK_STATUS)) {
      const log = gl.getProgramInfoLog(program) ?? '';
      gl.deleteProgram(program);
      throw new ShaderError(`Shader program ${desc.vert.name} + ${desc.frag.name} failed to link:\n${log.trim()}`, desc.vert.name, null);
    }
    this.handle = program;
    ctx.resources.add('program');
    const n = gl.getProgramParameter(program, gl.ACTIVE_UNIFORMS) as number;
    for (let i = 0; i < n; i++) {
      const info = gl.getActiveUniform(program, i);
      if (!info) continue;
      const name = info.name.replace(/\[0\]$/, '');
      this.uniforms.set(name, { location: gl.getUniformLocation(program, info.name), type: info.type });
    }
  }

  use(): this {
    this.ctx.gl.useProgram(this.handle);
    return this;
  }

  /**
   * The location of uniform `name` for a setter of GL type `glType`, or null when the compiler
   * removed it as unused.
   * @throws {ShaderError} for a name no source declares, or an active uniform of another type.
   */
  location(name: string, glType?: number): WebGLUniformLocation | null {
    const u = this.uniforms.get(name);
    if (!u) {
      if (this.declared.has(name)) return null;
      throw new ShaderError(`Program ${this.label} has no uniform '${name}' (is it misspelled?).`, this.label, null);
    }
    const gl = this.ctx.gl;
    if (glType !== undefined && u.type !== glType && !(glType === gl.INT && u.type === gl.BOOL)) {
      throw new ShaderError(`Program ${this.label}: uniform '${name}' is a ${typeName(gl, u.type)}, not a ${typeName(gl, glType)}.`, this.label, null);
    }
    return u.location;
  }

  // Setters take the program as bound (call use() first); a uniform the compiler dropped is
  // ignored, so a shader variant that leaves one out keeps working.
  float(name: string, v: number): this {
    const l = this.location(name, this.ctx.gl.FLOAT);
    if (l) this.ctx.gl.uniform1f(l, v);
    return this;
  }
  int(name: string, v: number): this {
    const l = this.location(name, this.ctx.gl.INT);
    if (l) this.ctx.gl.uniform1i(l, v);
    return this;
  }
  floatv(name: string, v: Float32Array): this {
    const l = this.location(name, this.ctx.gl.FLOAT);
    if (l) this.ctx.gl.uniform1fv(l, v);
    return this;
  }
  ivec2(name: string, x: number, y: number): this {
    const l = this.location(name, this.ctx.gl.INT_VEC2);
    if (l) this.ctx.gl.uniform2i(l, x, y);
    return this;
  }
  vec2(name: string, x: number, y: number): this {
    const l = this.location(name, this.ctx.gl.FLOAT_VEC2);
    if (l) this.ctx.gl.uniform2f(l, x, y);
    return this;
  }
  vec3(name: string, x: number, y: number, z: number): this {
    const l = this.location(name, this.ctx.gl.FLOAT_VEC3);
    if (l) this.ctx.gl.uniform3f(l, x, y, z);
    return this;
  }
  vec4(name: string, x: number, y: number, z: number, w: number): this {
    const l = this.location(name, this.ctx.gl.FLOAT_VEC4);
    if (l) this.ctx.gl.uniform4f(l, x, y, z, w);
    return this;
  }
  vec2v(name: string, v: Float32Array): this {
    const l = this.location(name, this.ctx.gl.FLOAT_VEC2);
    if (l) this.ctx.gl.uniform2fv(l, v);
    return this;
  }
  vec3v(name: string, v: Float32Array): this {
    const l = this.location(name, this.ctx.gl.FLOAT_VEC3);
    if (l) this.ctx.gl.uniform3fv(l, v);
    return this;
  }
  vec4v(name: string, v: Float32Array): this {
    const l = this.location(name, this.ctx.gl.FLOAT_VEC4);
    if (l) this.ctx.gl.uniform4fv(l, v);
    return this;
  }
  mat3(name: string, m: Float32Array): this {
    const l = this.location(name, this.ctx.gl.FLOAT_MAT3);
    if (l) this.ctx.gl.uniformMatrix3fv(l, false, m);
    return this;
  }
  mat4(name: string, m: Float32Array): this {
    const l = this.location(name, this.ctx.gl.FLOAT_MAT4);
    if (l) this.ctx.gl.uniformMatrix4fv(l, false, m);
    return this;
  }

  /**
   * Binds a sampler object (or null: the texture's own parameters) to the unit of sampler
   * uniform `name`, which `texture()` must have bound first. Unbind it after the draw: the unit
   * is shared with other programs.
   */
  samplerObject(name: string, sampler: WebGLSampler | null): this {
    const unit = this.samplerUnits.get(name);
    if (unit !== undefined) this.ctx.gl.bindSampler(unit, sampler);
    return this;
  }

  /** Binds a texture to a sampler uniform; each sampler gets a fixed unit, assigned on first use. */
  texture(name: string, target: number, texture: WebGLTexture | null): this {
    const { gl } = this.ctx;
    const l = this.location(name, target === gl.TEXTURE_CUBE_MAP ? gl.SAMPLER_CUBE : target === gl.TEXTURE_2D_ARRAY ? gl.SAMPLER_2D_ARRAY : gl.SAMPLER_2D);
    if (!l) return this;
    let unit = this.samplerUnits.get(name);
    if (unit === undefined) {
      unit = this.samplerUnits.size;
      this.samplerUnits.set(name, unit);
      gl.uniform1i(l, unit);
    }
    gl.activeTexture(gl.TEXTURE0 + unit);
    gl.bindTexture(target, texture);
    return this;
  }

  dispose(): void {
    if (!this.handle) return;
    this.ctx.gl.deleteProgram(this.handle);
    this.handle = null;
    this.ctx.resources.remove('program');
  }
}

function compile(
  gl: WebGL2RenderingContext,
  type: number,
  file: ShaderFile,
  chunks: Readonly<Record<string, string>>,
  defines: Readonly<Record<string, string | number>> | undefined,
  sources: Readonly<Record<string, string>>,
  declared: Set<string>,
): WebGLShader {
  let assembled: AssembledSource;
  try {
    assembled = assemble(file, chunks, defines);
  } catch (e) {
    throw new ShaderError((e as Error).message, file.name, null);
  }
  for (const m of assembled.text.matchAll(UNIFORM_DECLARATION)) declared.add(m[1]!);
  const shader = gl.createShader(type);
  if (!shader) throw new ShaderError(`Could not create a shader for ${file.name} (is the context lost?)`, file.name, null);
  gl.shaderSource(shader, assembled.text);
  gl.compileShader(shader);
  if (!gl.getShaderParameter(shader, gl.COMPILE_STATUS)) {
    const log = gl.getShaderInfoLog(shader) ?? '';
    gl.deleteShader(shader);
    const f = formatCompileLog(log, assembled, sources);
    throw new ShaderError(`Shader ${file.name} failed to compile:\n${f.text}`, f.file || file.name, f.line);
  }
  return shader;
}

/** `uniform [precision] type name` in GLSL ES 3.00 source. */
const UNIFORM_DECLARATION = /\buniform\s+(?:(?:lowp|mediump|highp)\s+)?\w+\s+(\w+)/g;

/** A GL type's GLSL name, for messages. */
function typeName(gl: WebGL2RenderingContext, type: number): string {
  const names: Record<number, string> = {
    [gl.FLOAT]: 'float', [gl.FLOAT_VEC2]: 'vec2', [gl.FLOAT_VEC3]: 'vec3', [gl.FLOAT_VEC4]: 'vec4',
    [gl.INT]: 'int', [gl.INT_VEC2]: 'ivec2', [gl.BOOL]: 'bool', [gl.FLOAT_MAT3]: 'mat3', [gl.FLOAT_MAT4]: 'mat4',
    [gl.SAMPLER_2D]: 'sampler2D', [gl.SAMPLER_CUBE]: 'samplerCube',
  };
  return names[type] ?? `GL type 0x${type.toString(16)}`;
}
