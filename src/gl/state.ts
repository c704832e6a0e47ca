import type { Framebuffer } from './framebuffer.ts';

/**
 * What a pass needs of the fixed-function state. Every field has a default, so a pass says only
 * what differs from "draw opaque into the canvas with the depth test", and nothing depends on
 * what the pass before it left behind.
 */
export interface PassState {
  /** Where it draws: a framebuffer, or null for the canvas (the default). */
  target?: Framebuffer | null;
  /** The viewport; the target's size (or `canvasSize`) by default. */
  viewport?: readonly [number, number, number, number];
  /** The depth test and its function: 'less' (the default), 'lequal', or false for none. */
  depth?: 'less' | 'lequal' | false;
  /** Whether depth is written (default true; ignored without the depth test). */
  depthWrite?: boolean;
  /** Whether colour is written (default true): false for depth-only passes. */
  colorWrite?: boolean;
  /** Back-face culling (default false). */
  cull?: boolean;
  /** A scissor box, or null for none (the default). */
  scissor?: readonly [number, number, number, number] | null;
}

/**
 * The one owner of GL's fixed-function state (depth, culling, blending, colour mask, scissor,
 * viewport, the bound draw framebuffer), as OGL's renderer and three.js's WebGLState keep it:
 * each pass declares what it needs with `apply()`, and only what differs from the current
 * state reaches GL. Blending stays off: no pass blends. Wrappers that must bind a framebuffer
 * for set-up (attaching, clearing, reading) tell the owner through `forget()`.
 */
export class GLState {
  private readonly gl: WebGL2RenderingContext;
  /** The canvas's drawing-buffer size, the default viewport for passes into it. */
  canvasWidth = 1;
  canvasHeight = 1;
  // The state GL is in, as far as this owner knows; undefined: unknown, set on next use.
  private fb: WebGLFramebuffer | null | undefined;
  private vp = [0, 0, 0, 0];
  private vpKnown = false;
  private depthTest: boolean | undefined;
  private depthFunc: number | undefined;
  private depthMask: boolean | undefined;
  private colorMask: boolean | undefined;
  private cullFace: boolean | undefined;
  private scissorTest: boolean | undefined;
  private readonly box = [0, 0, 0, 0];
  /** What clear() needs (all the defaults: colour and depth written, no scissor), reused. */
  private readonly clearPass: { target: Framebuffer | null } = { target: null };

  constructor(gl: WebGL2RenderingContext) {
    this.gl = gl;
    // Off for good: nothing blends, and culling culls back faces when on.
    gl.disable(gl.BLEND);
    gl.cullFace(gl.BACK);
  }

  /** Puts GL in the state a pass needs. */
  apply(p: PassState): void {
    const gl = this.gl;
    const target = p.target ?? null;
    const fb = target ? target.handle : null;
    if (fb !== this.fb) {
      gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
      this.fb = fb;
    }
    const v = p.viewport;
    const x = v ? v[0] : 0;
    const y = v ? v[1] : 0;
    const w = v ? v[2] : target ? target.width : this.canvasWidth;
    const h = v ? v[3] : target ? target.height : this.canvasHeight;
    if (!this.vpKnown || x !== this.vp[0] || y !== this.vp[1] || w !== this.vp[2] || h !== this.vp[3]) {
      gl.viewport(x, y, w, h);
      this.vp[0] = x;
      this.vp[1] = y;
      this.vp[2] = w;
      this.vp[3] = h;
      this.vpKnown = true;
    }
    const depth = p.depth ?? 'less';
    this.toggle(gl.DEPTH_TEST, depth !== false, 'depthTest');
    if (depth !== false) {
      const func = depth === 'lequal' ? gl.LEQUAL : gl.LESS;
      if (func !== this.depthFunc) {
        gl.depthFunc(func);
        this.depthFunc = func;
      }
      const write = p.depthWrite ?? true;
      if (write !== this.depthMask) {
        gl.depthMask(write);
        this.depthMask = write;
      }
    }
    const color = p.colorWrite ?? true;
    if (color !== this.colorMask) {
      gl.colorMask(color, color, color, color);
      this.colorMask = color;
    }
    this.toggle(gl.CULL_FACE, p.cull ?? false, 'cullFace');
    const s = p.scissor ?? null;
    this.toggle(gl.SCISSOR_TEST, s !== null, 'scissorTest');
    if (s && (s[0] !== this.box[0] || s[1] !== this.box[1] || s[2] !== this.box[2] || s[3] !== this.box[3])) {
      gl.scissor(s[0], s[1], s[2], s[3]);
      this.box[0] = s[0];
      this.box[1] = s[1];
      this.box[2] = s[2];
      this.box[3] = s[3];
    }
  }

  /**
   * Clears the target's colour (and depth, where `depth`) with the colour given: the mask and
   * scissor that clear() obeys are set for it, so a pass's leftovers cannot clip a clear.
   */
  clear(target: Framebuffer | null, r: number, g: number, b: number, a: number, depth: boolean): void {
    this.clearPass.target = target;
    this.apply(this.clearPass);
    const gl = this.gl;
    gl.clearColor(r, g, b, a);
    gl.clear(gl.COLOR_BUFFER_BIT | (depth ? gl.DEPTH_BUFFER_BIT : 0));
  }

  /** Someone bound another framebuffer (set-up, read-back): the next apply() binds again. */
  forget(): void {
    this.fb = undefined;
    this.vpKnown = false;
  }

  private toggle(cap: number, on: boolean, field: 'depthTest' | 'cullFace' | 'scissorTest'): void {
    if (this[field] === on) return;
    if (on) this.gl.enable(cap);
    else this.gl.disable(cap);
    this[field] = on;
  }
}
