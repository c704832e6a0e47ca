/**
 * Wakefield's public types, in one place: the library's entry (src/index.ts), the element and
 * the README's API section all speak of these. Units: metres, seconds, radians; y is up.
 */

/** The wave physics: deep water's dispersion, or the report's spring membrane (`waves`). */
export type WavesMode = 'dispersive' | 'springs';

/**
 * Options, with the same names as index.html's URL parameters and `<wake-field>`'s attributes.
 * An unknown or malformed value is an OptionError naming the option and the allowed values,
 * never a silent default.
 */
export interface WakefieldOptions {
  /** 'realtime' runs on requestAnimationFrame; 'manual' advances only with step(n). */
  clock?: 'realtime' | 'manual';
  /** Seeds everything random (sky clouds, foam noise), so frames are reproducible. */
  seed?: number;
  /** Starting camera. */
  camera?: 'first' | 'chase';
  /**
   * Render resolution scale and default simulation size. 'auto' (the default) is 'medium',
   * or 'low' where the browser draws WebGL in software (SwiftShader, llvmpipe…).
   */
  quality?: 'auto' | 'low' | 'medium' | 'high';
  /** Simulation cells per side (overrides the quality's default). */
  simSize?: number;
  /** URL of the boat's OBJ model. */
  model?: string;
  /** Keyboard, pointer and touch controls. */
  controls?: boolean;
  /** Speed/heading read-out and help overlay. */
  hud?: boolean;
  /**
   * 'sim' draws the simulation's height and spray textures instead of the scene. 'surface-xz'
   * and 'surface-y' draw only the sea, each pixel the drawn surface's own world position there
   * as 16-bit numbers (hi, lo) in two 8-bit channels: 'surface-xz' x mod 256 m in RG and the
   * high byte of z mod 256 m in B, 'surface-y' the height + 32 m over 64 m in RG and z's low
   * byte in B (two pages with the same seed and calls draw the same sea); the rest is black.
   * For tests and tools that check the drawn surface against `seaHeightAt`.
   */
  debug?: 'none' | 'sim' | 'surface-xz' | 'surface-y';
  /**
   * The wave physics: 'dispersive' (the default) is deep water, ω² = g·k, so a boat leaves
   * Kelvin's 19.5° wake; 'springs' is the report's spring-column membrane (one wave speed,
   * 3.6 m/s, a Mach cone).
   */
  waves?: WavesMode;
  /**
   * Wind speed at 19.5 m above the sea (m/s, 0 … 25): the fully developed wind sea it raises
   * (significant height ≈ 0.21·U²/g, peak period ≈ 0.73·U s). 0 is a glassy sea.
   */
  wind?: number;
  /** The compass direction the wind blows from (°, 0 … 360): 0 from −z, 90 from +x. */
  windFromDeg?: number;
  /**
   * Engine and water sound, synthesised (Web Audio): 'on' plays an outboard motor, the water's
   * rush and the hull's slaps once the user has clicked, tapped or pressed a key on the page
   * (browsers allow no sound before); 'off' (the library's default) makes no audio context.
   */
  sound?: 'on' | 'off';
}

/**
 * The boat's public state . Units: metres, m/s, radians. Heading 0 points along -z;
 * a positive heading change is a left turn (counter-clockwise seen from above).
 */
export interface BoatState {
  x: number;
  z: number;
  headingRad: number;
  /** Along the heading; negative when going astern. */
  speedMps: number;
  /** -1 full astern .. +1 full ahead. */
  throttle: number;
  /** -1 full left .. +1 full right (the way the bow swings). */
  rudder: number;
  /** Rise of the hull above the calm waterline (m), as the water carries it. Read-only. */
  readonly heaveM: number;
  /** Bow up (rad): trim with speed plus the pitch the water gives. Read-only. */
  readonly pitchRad: number;
  /** Starboard side down (rad): bank into a turn plus the roll the water gives. Read-only. */
  readonly rollRad: number;
}

/**
 * What `setBoat` takes: any of the fields. heaveM, pitchRad and rollRad are the water's: they
 * are accepted (so a state read from `boat` can be given back whole) and ignored.
 */
export type BoatInput = Partial<BoatState>;

/**
 * The camera's public state . yawRad/pitchRad are the look direction relative to
 * the boat: yaw 0 looks along the bow, positive yaw looks left; pitch 0 is level, negative
 * looks down. In 'chase' the camera sits behind that look direction, looking at the boat.
 */
export interface CameraState {
  mode: 'first' | 'chase';
  yawRad: number;
  pitchRad: number;
  /** Chase distance (m), within CHASE_DISTANCE_M. */
  distanceM: number;
}

/**
 * A CPU copy of the simulation (the public `readWater()` / `writeWater()` type): row-major N×N
 * arrays, i along +x, j along +z; (originX, originZ) is the world position of texel (0,0)'s
 * centre.
 */
export interface WaterSnapshot {
  size: number;
  cellSizeM: number;
  originX: number;
  originZ: number;
  /** Surface height above still water (m). */
  height: Float32Array;
  /** Vertical velocity of the surface (m/s). */
  velocity: Float32Array;
  /** Spray concentration (0..1). */
  spray: Float32Array;
  /**
   * The smooth slick the white water leaves (0..1), which outlasts the foam. `readWater()` always
   * gives it; `writeWater()` takes a copy without it as water with no slick.
   */
  slick?: Float32Array;
}

/** What `Wakefield.stats` reports. */
export interface Stats {
  /** Frames rendered. */
  frames: number;
  /** Fixed simulation steps run. */
  simSteps: number;
  /** Frames per second over the last second of real-time frames (0 with the manual clock). */
  fps: number;
  /** GPU milliseconds of a frame (the passes' sum), or null where the timer query is missing. */
  gpuMs: number | null;
  /** GPU milliseconds per pass (sky, sim, boat, sea …), where measured. */
  gpuPassMs: Record<string, number>;
  /** Sea-grid triangles drawn in the last frame. */
  seaTriangles: number;
  /**
   * The camera's exposure in the last frame: metered for the scene in view (a view onto the
   * sea alone is given more than one with the bright sky in it), 0 before the first frame.
   */
  exposure: number;
  /** Live GL objects this instance holds; 0 after destroy(). */
  liveObjects: number;
  /** Fixed steps the last real-time frame ran (at most 3: see MAX_STEPS_PER_FRAME in loop.ts). */
  stepsLastFrame: number;
  /**
   * Whether the simulation runs slower than the wall clock: frames too slow to keep up within
   * the last second (at most 3 steps a frame, never more), or a time scale below 1.
   */
  slowed: boolean;
  /**
   * Simulated seconds per wall-clock second in the real-time loop: 1, or less while frames are
   * too slow to hold 30 fps at the lowest render scale (src/governor.ts); 1 when not running.
   */
  timeScale: number;
  /**
   * The drawing buffer's size relative to the canvas's CSS pixels × devicePixelRatio: the
   * quality's own, or down to half of it while the real-time loop holds its frame rate.
   */
  renderScale: number;
  /** Drawing-buffer size in pixels. */
  width: number;
  height: number;
}

/** Where a Wakefield's sound stands (`wakefield.sound.state`). */
export type SoundState = 'off' | 'waiting' | 'running' | 'suspended' | 'closed';

/** The public face of a Wakefield's sound (`wakefield.sound`). */
export interface SoundControl {
  /** Whether sound is wanted: the `sound` option, changed at any time (a mute button). */
  on: boolean;
  /**
   * 'off': not wanted; 'waiting': wanted, before the user's first gesture (no context yet);
   * 'running'; 'suspended' (the page is hidden, or a browser holds it); 'closed': destroyed.
   */
  readonly state: SoundState;
  /** The audio context once one is made (for tools and tests), else null. */
  readonly context: AudioContext | null;
}
