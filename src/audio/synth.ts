import { mulberry32 } from '../math/scalar.ts';
import { firingHz, type EngineState } from './engine.ts';

/**
 * The boat's sound as one Web Audio graph, synthesised (no sample files), built on any
 * BaseAudioContext: the page's AudioContext, or an OfflineAudioContext that renders a sequence
 * of engine states to a buffer (how the tests hear it).
 *
 *     const graph = buildBoatSound(ctx);
 *     graph.output.connect(ctx.destination);
 *     graph.start(0);
 *     graph.apply(state, ctx.currentTime);   // each frame, or at scheduled times offline
 *
 * Three voices, each with its own gain node (so a test can listen to one alone):
 * - the motor: a sawtooth at the firing frequency (src/audio/engine.ts), through a low-pass that
 *   opens with the revolutions, its level roughened by noise as the load grows, plus a band of
 *   noise around its third harmonic for the exhaust's rasp;
 * - the rush: noise through a band-pass that rises with the boat's speed, louder as it goes;
 * - the slap: noise through a low-pass, struck by a fast attack and a short decay.
 */
export interface BoatSoundGraph {
  readonly output: GainNode;
  readonly motor: GainNode;
  readonly rush: GainNode;
  readonly slap: GainNode;
  start(when: number): void;
  /** Sets every voice for an engine state from time `when` (s, the context's clock). */
  apply(state: EngineState, when: number): void;
  /** Stops the sources and disconnects the graph. */
  dispose(): void;
}

/** Seconds of noise in the looped buffer (long enough that its repeat is not heard). */
const NOISE_S = 2;
/** How fast the voices follow a new state (s): smooth at a frame's rate, no zipper noise. */
const FOLLOW_S = 0.04;
/** Levels: the motor at idle and at full load, the rush at top speed, the loudest slap. */
const MOTOR_IDLE_GAIN = 0.16;
const MOTOR_FULL_GAIN = 0.32;
const RUSH_FULL_GAIN = 0.5;
const RUSH_FULL_MPS = 12;
const SLAP_GAIN = 4;
const SLAP_ATTACK_S = 0.004;
const SLAP_DECAY_S = 0.12;

export function buildBoatSound(ctx: BaseAudioContext): BoatSoundGraph {
  const sr = ctx.sampleRate;
  const noiseBuffer = ctx.createBuffer(1, Math.round(NOISE_S * sr), sr);
  const data = noiseBuffer.getChannelData(0);
  // Seeded: the same sound run after run, offline and in tests.
  const rnd = mulberry32(0x5eed);
  for (let i = 0; i < data.length; i++) data[i] = rnd() * 2 - 1;
  const noise = ctx.createBufferSource();
  noise.buffer = noiseBuffer;
  noise.loop = true;

  // The voices meet in `mix`; a compressor keeps a loud slap over a full motor from clipping.
  const mix = ctx.createGain();
  const limiter = ctx.createDynamicsCompressor();
  limiter.threshold.value = -6;
  limiter.ratio.value = 8;
  const output = ctx.createGain();
  output.gain.value = 0.8;
  mix.connect(limiter).connect(output);

  // The motor.
  const osc = ctx.createOscillator();
  osc.type = 'sawtooth';
  osc.frequency.value = firingHz(900);
  const tone = ctx.createBiquadFilter();
  tone.type = 'lowpass';
  tone.Q.value = 0.9;
  const rough = ctx.createGain();
  rough.gain.value = 1;
  // Load roughens the level: slow noise (a low-pass at a few tens of Hz) added to the gain.
  const wobble = ctx.createBiquadFilter();
  wobble.type = 'lowpass';
  wobble.frequency.value = 28;
  const wobbleDepth = ctx.createGain();
  wobbleDepth.gain.value = 0;
  noise.connect(wobble).connect(wobbleDepth).connect(rough.gain);
  const rasp = ctx.createBiquadFilter();
  rasp.type = 'bandpass';
  rasp.Q.value = 4;
  const raspGain = ctx.createGain();
  raspGain.gain.value = 0;
  const motor = ctx.createGain();
  motor.gain.value = MOTOR_IDLE_GAIN;
  osc.connect(tone).connect(rough).connect(motor);
  noise.connect(rasp).connect(raspGain).connect(motor);
  motor.connect(mix);

  // The water's rush.
  const rushBand = ctx.createBiquadFilter();
  rushBand.type = 'bandpass';
  rushBand.Q.value = 0.6;
  const rush = ctx.createGain();
  rush.gain.value = 0;
  noise.connect(rushBand).connect(rush).connect(mix);

  // The slap.
  const slapTone = ctx.createBiquadFilter();
  slapTone.type = 'lowpass';
  slapTone.frequency.value = 900;
  slapTone.Q.value = 1.2;
  const slap = ctx.createGain();
  slap.gain.value = 0;
  noise.connect(slapTone).connect(slap).connect(mix);

  const nodes: AudioNode[] = [noise, osc, tone, rough, wobble, wobbleDepth, rasp, raspGain, motor, rushBand, rush, slapTone, slap, mix, limiter, output];
  let started = false;

  return {
    output,
    motor,
    rush,
    slap,
    start(when) {
      if (started) return;
      started = true;
      osc.start(when);
      noise.start(when);
    },
    apply(s, when) {
      const f = firingHz(s.rpm);
      const load = Math.min(Math.max(s.load, 0), 1);
      osc.frequency.setTargetAtTime(f, when, FOLLOW_S);
      tone.frequency.setTargetAtTime(f * (5 + 5 * load), when, FOLLOW_S);
      rasp.frequency.setTargetAtTime(f * 3, when, FOLLOW_S);
      raspGain.gain.setTargetAtTime(0.05 + 0.25 * load, when, FOLLOW_S);
      wobbleDepth.gain.setTargetAtTime(0.8 * load, when, FOLLOW_S);
      const revs = Math.min(Math.max((s.rpm - 900) / 4700, 0), 1);
      motor.gain.setTargetAtTime(MOTOR_IDLE_GAIN + (MOTOR_FULL_GAIN - MOTOR_IDLE_GAIN) * Math.max(revs, load), when, FOLLOW_S);
      const v = Math.min(s.speedMps / RUSH_FULL_MPS, 1.3);
      rushBand.frequency.setTargetAtTime(350 + 90 * s.speedMps, when, FOLLOW_S);
      rush.gain.setTargetAtTime(RUSH_FULL_GAIN * v * Math.sqrt(v), when, FOLLOW_S);
      if (s.slap > 0) {
        const g = slap.gain;
        g.cancelScheduledValues(when);
        g.setValueAtTime(0, when);
        g.linearRampToValueAtTime(SLAP_GAIN * s.slap, when + SLAP_ATTACK_S);
        g.setTargetAtTime(0, when + SLAP_ATTACK_S, SLAP_DECAY_S / 3);
      }
    },
    dispose() {
      if (started) {
        osc.stop();
        noise.stop();
      }
      for (const n of nodes) n.disconnect();
    },
  };
}
