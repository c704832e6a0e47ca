import { UnsupportedError, WakefieldError } from '../errors.ts';
import { GLState } from './state.ts';

/**
 * One WebGL2 context and what it can do, probed once at start-up (docs/conventions.md, 7). Everything in
 * src/gl/ takes a GLContext first; nothing holds a global `gl`.
 */
export interface Capabilities {
  /** Internal format the simulation renders to: RGBA32F where possible, else RGBA16F. */
  readonly simFormat: 'rgba32f' | 'rgba16f';
  /** Whether RGBA16F can be a render target (EXT_color_buffer_float or _half_float). */
  readonly halfFloatTarget: boolean;
  /** Whether RGBA32F textures may be sampled with LINEAR filtering. */
  readonly floatLinear: boolean;
  /** EXT_disjoint_timer_query_webgl2, or null when the browser has none. */
  readonly timerQuery: TimerQueryExt | null;
  readonly maxVertexTextureUnits: number;
  readonly maxTextureSize: number;
  /** Colour outputs one draw may write: MAX_DRAW_BUFFERS and MAX_COLOR_ATTACHMENTS, the less (≥ 4). */
  readonly maxDrawBuffers: number;
}

/** The timer-query extension's constants (the object has no TypeScript type in lib.dom). */
export interface TimerQueryExt {
  readonly TIME_ELAPSED_EXT: number;
  readonly GPU_DISJOINT_EXT: number;
}

/** Counts live GL objects by kind so tests can assert that destroy() leaves nothing behind. */
export class ResourceCounter {
  private readonly counts = new Map<string, number>();

  add(kind: string): void {
    this.counts.set(kind, (this.counts.get(kind) ?? 0) + 1);
  }

  remove(kind: string): void {
    this.counts.set(kind, (this.counts.get(kind) ?? 0) - 1);
  }

  /** Live objects in all, or of one kind. */
  live(kind?: string): number {
    if (kind !== undefined) return this.counts.get(kind) ?? 0;
    let n = 0;
    for (const c of this.counts.values()) n += c;
    return n;
  }
}

export interface GLContext {
  readonly gl: WebGL2RenderingContext;
  readonly caps: Capabilities;
  readonly resources: ResourceCounter;
  /** The one owner of the fixed-function state: passes declare what they need through it. */
  readonly state: GLState;
}

/** Options to getContext; the defaults suit a page that other code screenshots. */
export interface ContextOptions {
  antialias?: boolean;
  preserveDrawingBuffer?: boolean;
}

/** Creates the WebGL2 context and probes what it can render to; throws UnsupportedError. */
export function createContext(canvas: HTMLCanvasElement, options: ContextOptions = {}): GLContext {
  claimCanvas(canvas);
  const gl = canvas.getContext('webgl2', {
    antialias: options.antialias ?? true,
    alpha: false,
    depth: true,
    stencil: false,
    premultipliedAlpha: false,
    preserveDrawingBuffer: options.preserveDrawingBuffer ?? false,
    powerPreference: 'high-performance',
  });
  if (!gl) {
    const other = otherContextOf(canvas);
    if (other) {
      throw new WakefieldError(
        'canvas',
        `This canvas already has a ${other} context, and a canvas holds one kind of context for good: give Wakefield a canvas of its own.`,
      );
    }
    throw new UnsupportedError(
      'This browser cannot run Wakefield: it has no WebGL2 (or WebGL2 is turned off). ' +
        'Try a current Chrome, Edge, Firefox or Safari with hardware acceleration on.',
    );
  }
  // Born lost (the GPU is resetting, or the page has too many contexts): every probe below
  // would fail and blame a missing capability, so say what happened instead.
  if (gl.isContextLost()) {
    throw new WakefieldError(
      'contextlost',
      'The graphics context was lost as soon as it was made (the GPU is resetting, or the page has too many WebGL canvases). Reload the page to try again.',
    );
  }
  return { gl, caps: probeCapabilities(gl), resources: new ResourceCounter(), state: new GLState(gl) };
}

/** A context releaseContext() gave back, and how far the browser has got with it. */
interface Released {
  readonly gl: WebGL2RenderingContext;
  /** A lost context hands out no extensions: this one is kept from before the loss. */
  readonly ext: WEBGL_lose_context;
  /** The lost event has been dispatched: only then does the browser allow a restore. */
  dispatched: boolean;
  /** A new Wakefield wants the context back once that is allowed. */
  wanted: boolean;
}
/** By canvas, so asking about a canvas never makes it a context. */
const released = new WeakMap<HTMLCanvasElement | OffscreenCanvas, Released>();

/**
 * Gives the context back to the browser now rather than at garbage collection: browsers cap the
 * live contexts of a page (about 16 in Chromium) and evict the oldest, which can be a mounted
 * Wakefield's. A later Wakefield on the same canvas asks for it back with reclaimContext().
 */
export function releaseContext(ctx: GLContext): void {
  const { gl } = ctx;
  if (gl.isContextLost() || released.has(gl.canvas)) return;
  const ext = gl.getExtension('WEBGL_lose_context');
  if (!ext) return;
  const r: Released = { gl, ext, dispatched: false, wanted: false };
  released.set(gl.canvas, r);
  (gl.canvas as HTMLCanvasElement).addEventListener(
    'webglcontextlost',
    (e) => {
      // Without preventDefault the browser never hands the context back. It allows the restore
      // once the dispatch is over, so the flag (and a restore asked for meanwhile) waits a task.
      e.preventDefault();
      setTimeout(() => {
        r.dispatched = true;
        if (r.wanted) r.ext.restoreContext();
      }, 0);
    },
    { once: true },
  );
  ext.loseContext();
}

/**
 * For a context destroyed while lost: the browser may still hand it back (the loss was
 * prevented from being final), so it is released as soon as it does, unless a newer Wakefield
 * on the canvas has taken it by then.
 */
export function releaseWhenRestored(ctx: GLContext): void {
  const canvas = ctx.gl.canvas as HTMLCanvasElement;
  const owners = (restoredOwners.get(canvas) ?? 0) + 1;
  restoredOwners.set(canvas, owners);
  canvas.addEventListener(
    'webglcontextrestored',
    () => {
      if (restoredOwners.get(canvas) === owners) releaseContext(ctx);
    },
    { once: true },
  );
}
/** A count per canvas, so a release waiting for a restore knows a newer owner came. */
const restoredOwners = new WeakMap<HTMLCanvasElement, number>();

/** A newer Wakefield on this canvas: a release still waiting for a restore stands down. */
export function claimCanvas(canvas: HTMLCanvasElement): void {
  restoredOwners.set(canvas, (restoredOwners.get(canvas) ?? 0) + 1);
}

/**
 * For a canvas whose context an earlier Wakefield released: asks the browser for it back and
 * returns it, still lost; a 'webglcontextrestored' event on the canvas says when it is back.
 * Null when the canvas holds no released context.
 */
export function reclaimContext(canvas: HTMLCanvasElement): WebGL2RenderingContext | null {
  const r = released.get(canvas);
  if (!r) return null;
  claimCanvas(canvas);
  released.delete(canvas);
  if (r.dispatched) r.ext.restoreContext();
  else r.wanted = true;
  return r.gl;
}

/**
 * Which other kind of context a canvas holds, when getContext('webgl2') gave none though this
 * browser has WebGL2 (a fresh canvas gets one); null when the browser itself lacks WebGL2.
 * Asking a canvas that already holds a context for another kind returns null and creates
 * nothing, so the questions below have no side effect on such a canvas.
 */
function otherContextOf(canvas: HTMLCanvasElement): string | null {
  const probe = canvas.ownerDocument?.createElement('canvas').getContext('webgl2');
  if (!probe) return null;
  probe.getExtension('WEBGL_lose_context')?.loseContext();
  if (canvas.getContext('2d')) return '2-D';
  if (canvas.getContext('webgl')) return 'WebGL 1';
  if (canvas.getContext('bitmaprenderer')) return 'bitmap renderer';
  return 'non-WebGL2';
}

/** Renderers that draw WebGL on the CPU, by the names browsers report for them. */
const SOFTWARE_RENDERER = /SwiftShader|llvmpipe|softpipe|lavapipe|Software Rasterizer|Microsoft Basic Render/i;
let softwareRenderer: boolean | undefined;

/**
 * Whether this browser draws WebGL in software, asked once per page on a throwaway context (the
 * real one cannot be made before its antialias attribute is known, which depends on the answer).
 * False where there is no WebGL2 at all: createContext then says what is missing.
 */
export function isSoftwareRenderer(doc: Document): boolean {
  if (softwareRenderer !== undefined) return softwareRenderer;
  const gl = doc.createElement('canvas').getContext('webgl2');
  // No answer to keep from a context born lost (the GPU is resetting): ask again next time.
  if (!gl || gl.isContextLost()) return false;
  let name = String(gl.getParameter(gl.RENDERER) ?? '');
  // Chromium and Safari mask RENDERER as 'WebKit WebGL' and tell the real name through the
  // extension; Firefox tells it here and warns that the extension is deprecated.
  if (/^WebKit WebGL$/i.test(name)) {
    const info = gl.getExtension('WEBGL_debug_renderer_info');
    if (info) name = String(gl.getParameter(info.UNMASKED_RENDERER_WEBGL) ?? '');
  }
  gl.getExtension('WEBGL_lose_context')?.loseContext();
  softwareRenderer = SOFTWARE_RENDERER.test(name);
  return softwareRenderer;
}

/** Probes the context once; exported so a context made elsewhere can be described the same way. */
export function probeCapabilities(gl: WebGL2RenderingContext): Capabilities {
  const colorFloat = gl.getExtension('EXT_color_buffer_float') !== null;
  const colorHalf = colorFloat || gl.getExtension('EXT_color_buffer_half_float') !== null;
  const floatLinear = gl.getExtension('OES_texture_float_linear') !== null;
  const timerQuery = gl.getExtension('EXT_disjoint_timer_query_webgl2') as TimerQueryExt | null;

  // An extension can be advertised and the format still be refused by the driver, so each
  // candidate is tried for real: a 1×1 texture attached to a framebuffer must be complete.
  let simFormat: Capabilities['simFormat'] | null = null;
  if (colorFloat && canRenderTo(gl, gl.RGBA32F, gl.FLOAT)) simFormat = 'rgba32f';
  const halfOk = colorHalf && canRenderTo(gl, gl.RGBA16F, gl.HALF_FLOAT);
  if (simFormat === null && halfOk) simFormat = 'rgba16f';
  if (simFormat === null) {
    throw new UnsupportedError(
      'This browser cannot render to floating-point textures (EXT_color_buffer_float or ' +
        'EXT_color_buffer_half_float), which the water simulation needs.',
    );
  }
  return {
    simFormat,
    halfFloatTarget: halfOk,
    floatLinear,
    timerQuery,
    maxVertexTextureUnits: gl.getParameter(gl.MAX_VERTEX_TEXTURE_IMAGE_UNITS) as number,
    maxTextureSize: gl.getParameter(gl.MAX_TEXTURE_SIZE) as number,
    maxDrawBuffers: Math.min(gl.getParameter(gl.MAX_DRAW_BUFFERS) as number, gl.getParameter(gl.MAX_COLOR_ATTACHMENTS) as number),
  };
}

function canRenderTo(gl: WebGL2RenderingContext, internalFormat: number, type: number): boolean {
  const tex = gl.createTexture();
  const fb = gl.createFramebuffer();
  gl.bindTexture(gl.TEXTURE_2D, tex);
  gl.texImage2D(gl.TEXTURE_2D, 0, internalFormat, 1, 1, 0, gl.RGBA, type, null);
  gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
  gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, tex, 0);
  const ok = gl.checkFramebufferStatus(gl.FRAMEBUFFER) === gl.FRAMEBUFFER_COMPLETE;
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  gl.bindTexture(gl.TEXTURE_2D, null);
  gl.deleteFramebuffer(fb);
  gl.deleteTexture(tex);
  // A refused format leaves INVALID_ENUM/INVALID_OPERATION behind; clear it so it is not
  // blamed on whatever runs next.
  while (gl.getError() !== gl.NO_ERROR) {
    /* drain */
  }
  return ok;
}
