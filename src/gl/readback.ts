import type { GLContext } from './context.ts';
import type { Framebuffer } from './framebuffer.ts';

/**
 * Reads `fb`'s first colour attachment (width×height RGBA floats from its corner) into `into`
 * now, waiting for every command before it: for tests, tools and `seaHeightAt`, never a frame.
 */
export function readFloatPixels(ctx: GLContext, fb: Framebuffer, width: number, height: number, into: Float32Array): Float32Array {
  return readPixelsNow(ctx, fb, width, height, into);
}

/** The same for either kind of attachment: floats from a float one, bytes from an RGBA8 one. */
export function readPixelsNow<T extends Float32Array | Uint8Array>(ctx: GLContext, fb: Framebuffer, width: number, height: number, into: T): T {
  const { gl } = ctx;
  gl.bindFramebuffer(gl.READ_FRAMEBUFFER, fb.handle);
  gl.readPixels(0, 0, width, height, gl.RGBA, into instanceof Float32Array ? gl.FLOAT : gl.UNSIGNED_BYTE, into);
  gl.bindFramebuffer(gl.READ_FRAMEBUFFER, null);
  ctx.state.forget();
  return into;
}

const FINISH_PIXEL = new Uint8Array(4);

/**
 * Waits until the GPU has run every command sent so far: a one-pixel read of the canvas, the
 * surest finish WebGL has (for timing work, never in a frame).
 */
export function waitForGpu(ctx: GLContext): void {
  const { gl } = ctx;
  gl.bindFramebuffer(gl.READ_FRAMEBUFFER, null);
  gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, FINISH_PIXEL);
  ctx.state.forget();
}
/**
 * A GPU→CPU copy of a float framebuffer that never stalls a frame: `start()` has the GPU copy
 * the pixels into a pixel-pack buffer and puts a fence after it; `poll()` takes them into CPU
 * memory only once the fence has passed, so the CPU never waits for the GPU to finish the
 * frames in flight (a plain readPixels waits for all of them). One copy in flight at a time.
 */
export class AsyncReadback {
  private readonly ctx: GLContext;
  private buffer: WebGLBuffer | null;
  private fence: WebGLSync | null = null;
  private readonly byteLength: number;
  readonly width: number;
  readonly height: number;

  /** For `width`×`height` RGBA float pixels. */
  constructor(ctx: GLContext, width: number, height: number) {
    this.ctx = ctx;
    this.width = width;
    this.height = height;
    this.byteLength = width * height * 16;
    const { gl } = ctx;
    this.buffer = gl.createBuffer();
    ctx.resources.add('buffer');
    gl.bindBuffer(gl.PIXEL_PACK_BUFFER, this.buffer);
    gl.bufferData(gl.PIXEL_PACK_BUFFER, this.byteLength, gl.STREAM_READ);
    gl.bindBuffer(gl.PIXEL_PACK_BUFFER, null);
  }

  /**
   * Reads one pixel of `fb` into the buffer, with no fence. The first float read-back of a
   * context costs SwiftShader about 0.7 s (it builds its conversion routine); paid here, at
   * start-up while the model loads, it is not a hitch half a second into the drive.
   */
  warmUp(fb: Framebuffer): void {
    const { gl } = this.ctx;
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, fb.handle);
    gl.bindBuffer(gl.PIXEL_PACK_BUFFER, this.buffer);
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.FLOAT, 0);
    gl.bindBuffer(gl.PIXEL_PACK_BUFFER, null);
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, null);
    this.ctx.state.forget();
  }

  /** Whether a copy is on its way (started, not yet taken). */
  get pending(): boolean {
    return this.fence !== null;
  }

  /** Starts copying `fb`'s first colour attachment; false when a copy is already in flight. */
  start(fb: Framebuffer): boolean {
    if (this.fence || !this.buffer) return false;
    const { gl } = this.ctx;
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, fb.handle);
    gl.bindBuffer(gl.PIXEL_PACK_BUFFER, this.buffer);
    // New storage for each copy. Chromium keeps a shadow of a READ buffer written before a fence,
    // to serve the read without a round trip; here (ANGLE + SwiftShader) that shadow is never
    // used, and a buffer written again while it holds one logs a performance warning on every
    // copy. New storage drops the old shadow quietly (docs/performance.md, "Read-backs").
    gl.bufferData(gl.PIXEL_PACK_BUFFER, this.byteLength, gl.STREAM_READ);
    gl.readPixels(0, 0, this.width, this.height, gl.RGBA, gl.FLOAT, 0);
    gl.bindBuffer(gl.PIXEL_PACK_BUFFER, null);
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, null);
    this.ctx.state.forget();
    this.fence = gl.fenceSync(gl.SYNC_GPU_COMMANDS_COMPLETE, 0);
    if (this.fence) this.ctx.resources.add('sync');
    // Without the flush the fence may sit in the command queue and never be seen to pass.
    gl.flush();
    return this.fence !== null;
  }

  /**
   * Takes the copy into `into` (width×height×4 floats) if the GPU has finished it.
   * @returns whether `into` now holds a finished copy.
   */
  poll(into: Float32Array, wait = false): boolean {
    if (!this.fence || !this.buffer) return false;
    const { gl } = this.ctx;
    // `wait`: take it even before the fence is seen to pass (the buffer read then waits for the
    // GPU to finish the copy; a fence's status only changes between tasks, so within one task
    // it would never be seen to). For a copy started a task or a batch of steps ago.
    const status = gl.getSyncParameter(this.fence, gl.SYNC_STATUS);
    if (status !== gl.SIGNALED && !wait) return false;
    this.deleteFence();
    gl.bindBuffer(gl.PIXEL_PACK_BUFFER, this.buffer);
    gl.getBufferSubData(gl.PIXEL_PACK_BUFFER, 0, into, 0, this.width * this.height * 4);
    gl.bindBuffer(gl.PIXEL_PACK_BUFFER, null);
    return true;
  }

  /** Forgets a copy in flight (the state it was copying was replaced). */
  cancel(): void {
    this.deleteFence();
  }

  private deleteFence(): void {
    if (!this.fence) return;
    this.ctx.gl.deleteSync(this.fence);
    this.fence = null;
    this.ctx.resources.remove('sync');
  }

  dispose(): void {
    this.deleteFence();
    if (!this.buffer) return;
    this.ctx.gl.deleteBuffer(this.buffer);
    this.buffer = null;
    this.ctx.resources.remove('buffer');
  }
}
