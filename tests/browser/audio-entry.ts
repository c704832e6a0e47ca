// The audio modules as one bundle for a page (tests/browser/play.spec.ts renders them offline).
export * from '../../src/audio/synth.ts';
export * from '../../src/audio/engine.ts';
