// Every shader file, imported as text by the bundler (docs/conventions.md, 4), and the chunks that
// `#include` may pull in. File names travel with the text so errors can name them.
import fullscreenVert from '../shaders/fullscreen.vert?raw';
import skyBakeFrag from '../shaders/sky-bake.frag?raw';
import skyVert from '../shaders/sky.vert?raw';
import skyFrag from '../shaders/sky.frag?raw';
import simStepFrag from '../shaders/sim-step.frag?raw';
import simSurfaceFrag from '../shaders/sim-surface.frag?raw';
import simDebugFrag from '../shaders/sim-debug.frag?raw';
import simProbeFrag from '../shaders/sim-probe.frag?raw';
import simDrawnFrag from '../shaders/sim-drawn.frag?raw';
import seaVert from '../shaders/sea.vert?raw';
import seaFrag from '../shaders/sea.frag?raw';
import boatVert from '../shaders/boat.vert?raw';
import boatFrag from '../shaders/boat.frag?raw';
import hullGlsl from '../shaders/hull.glsl?raw';
import noiseGlsl from '../shaders/noise.glsl?raw';
import skyColorGlsl from '../shaders/sky-color.glsl?raw';
import skyDomeGlsl from '../shaders/sky-dome.glsl?raw';
import tonemapGlsl from '../shaders/tonemap.glsl?raw';
import waveSpringGlsl from '../shaders/wave-spring.glsl?raw';
import spectralInGlsl from '../shaders/spectral-in.glsl?raw';
import fftFrag from '../shaders/fft.frag?raw';
import sprayVert from '../shaders/spray.vert?raw';
import sprayFrag from '../shaders/spray.frag?raw';
import spectralRotateFrag from '../shaders/spectral-rotate.frag?raw';
import spectralPostFrag from '../shaders/spectral-post.frag?raw';
import sincosGlsl from '../shaders/sincos.glsl?raw';
import whiteWaterGlsl from '../shaders/white-water.glsl?raw';
import farCoupleFrag from '../shaders/far-couple.frag?raw';
import farSurfaceFrag from '../shaders/far-surface.frag?raw';
import type { ShaderFile } from './gl/shader-source.ts';

const file = (name: string, source: string): ShaderFile => ({ name, source });

export const SHADERS = {
  fullscreenVert: file('fullscreen.vert', fullscreenVert),
  skyBakeFrag: file('sky-bake.frag', skyBakeFrag),
  skyVert: file('sky.vert', skyVert),
  skyFrag: file('sky.frag', skyFrag),
  seaVert: file('sea.vert', seaVert),
  seaFrag: file('sea.frag', seaFrag),
  boatVert: file('boat.vert', boatVert),
  sprayVert: file('spray.vert', sprayVert),
  sprayFrag: file('spray.frag', sprayFrag),
  boatFrag: file('boat.frag', boatFrag),
  simStepFrag: file('sim-step.frag', simStepFrag),
  simSurfaceFrag: file('sim-surface.frag', simSurfaceFrag),
  simDebugFrag: file('sim-debug.frag', simDebugFrag),
  simProbeFrag: file('sim-probe.frag', simProbeFrag),
  simDrawnFrag: file('sim-drawn.frag', simDrawnFrag),
  fftFrag: file('fft.frag', fftFrag),
  spectralRotateFrag: file('spectral-rotate.frag', spectralRotateFrag),
  spectralPostFrag: file('spectral-post.frag', spectralPostFrag),
  farCoupleFrag: file('far-couple.frag', farCoupleFrag),
  farSurfaceFrag: file('far-surface.frag', farSurfaceFrag),
} as const;

export const CHUNKS: Readonly<Record<string, string>> = {
  'noise.glsl': noiseGlsl,
  'sky-color.glsl': skyColorGlsl,
  'sky-dome.glsl': skyDomeGlsl,
  'tonemap.glsl': tonemapGlsl,
  'hull.glsl': hullGlsl,
  'sincos.glsl': sincosGlsl,
  'spectral-in.glsl': spectralInGlsl,
  'white-water.glsl': whiteWaterGlsl,
  // Wave operators (src/sim/wave-operator.ts), each included as 'wave-op.glsl' by the sim step.
  'wave-spring.glsl': waveSpringGlsl,
};
