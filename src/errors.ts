/**
 * Every fatal error Wakefield raises is one of these typed errors (docs/conventions.md, 6). The page entry and
 * the `<wake-field>` element catch them and show `message` to the user, so messages are written
 * as sentences a user can act on.
 */
export class WakefieldError extends Error {
  /** A stable machine-readable kind, e.g. 'unsupported', 'shader', 'option'. */
  readonly kind: string;
  constructor(kind: string, message: string) {
    super(message);
    this.kind = kind;
  }
  // Every class names itself with a string literal, not `new.target.name`: a minifier renames
  // classes, so a derived name would read 'A' in the built library, its logs and error events.
  override name = 'WakefieldError';
}

/** The browser lacks something Wakefield needs (WebGL2, a float render target, …). */
export class UnsupportedError extends WakefieldError {
  override name = 'UnsupportedError';
  constructor(message: string) {
    super('unsupported', message);
  }
}

/** A shader failed to compile or a program failed to link; the message names file and line. */
export class ShaderError extends WakefieldError {
  override name = 'ShaderError';
  readonly file: string;
  readonly line: number | null;
  constructor(message: string, file: string, line: number | null) {
    super('shader', message);
    this.file = file;
    this.line = line;
  }
}

/** A framebuffer is incomplete; the message names its attachments' formats. */
export class FramebufferError extends WakefieldError {
  override name = 'FramebufferError';
  constructor(message: string) {
    super('framebuffer', message);
  }
}

/** An option (URL parameter, element attribute or createWakefield option) is unknown or malformed. */
export class OptionError extends WakefieldError {
  override name = 'OptionError';
  readonly option: string;
  constructor(option: string, message: string) {
    super('option', message);
    this.option = option;
  }
}

/** A simulation parameter set is outside what the numerical scheme can integrate stably. */
export class SimulationError extends WakefieldError {
  override name = 'SimulationError';
  constructor(message: string) {
    super('simulation', message);
  }
}

/** An asset could not be fetched (HTTP status, network failure, wrong content). */
export class LoadError extends WakefieldError {
  override name = 'LoadError';
  readonly url: string;
  constructor(url: string, message: string) {
    super('load', message);
    this.url = url;
  }
}
