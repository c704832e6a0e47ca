import { test, expect } from '@playwright/test';
import { GLState } from '../../src/gl/state.ts';

// The state owner against a stand-in context that records every call: a pass gets what it
// declares whatever ran before it, and nothing already in place is sent to GL again.
function fakeGl() {
  const calls: string[] = [];
  const C = { BLEND: 1, DEPTH_TEST: 2, CULL_FACE: 3, SCISSOR_TEST: 4, BACK: 5, LESS: 6, LEQUAL: 7, FRAMEBUFFER: 8, COLOR_BUFFER_BIT: 16, DEPTH_BUFFER_BIT: 32 };
  const rec = (name: string) => (...a: unknown[]) => calls.push(`${name}(${a.map((x) => (typeof x === 'object' && x ? 'fb' : String(x))).join(',')})`);
  const gl = {
    ...C,
    enable: rec('enable'), disable: rec('disable'), cullFace: rec('cullFace'), depthFunc: rec('depthFunc'), depthMask: rec('depthMask'),
    colorMask: rec('colorMask'), viewport: rec('viewport'), scissor: rec('scissor'), bindFramebuffer: rec('bindFramebuffer'),
    clearColor: rec('clearColor'), clear: rec('clear'),
  };
  return { gl: gl as unknown as WebGL2RenderingContext, calls };
}

test('a pass gets the state it declares, whatever the pass before it left', () => {
  const { gl, calls } = fakeGl();
  const s = new GLState(gl);
  s.canvasWidth = 640;
  s.canvasHeight = 360;
  const fb = { handle: {}, width: 256, height: 256 } as never;
  // A depth-only pass with culling and a scissor, into a framebuffer…
  s.apply({ target: fb, depth: 'lequal', depthWrite: false, colorWrite: false, cull: true, scissor: [1, 2, 3, 4] });
  calls.length = 0;
  // …then a default pass: everything that differs from the defaults is put back by the owner.
  s.apply({});
  expect(calls).toEqual(['bindFramebuffer(8,null)', 'viewport(0,0,640,360)', 'depthFunc(6)', 'depthMask(true)', 'colorMask(true,true,true,true)', 'disable(3)', 'disable(4)']);
});

test('state already in place is not sent again', () => {
  const { gl, calls } = fakeGl();
  const s = new GLState(gl);
  s.apply({ depth: false });
  calls.length = 0;
  s.apply({ depth: false });
  expect(calls).toEqual([]);
  // forget(): someone else bound a framebuffer, so the next pass binds and sets its viewport again.
  s.forget();
  s.apply({ depth: false });
  expect(calls).toEqual(['bindFramebuffer(8,null)', 'viewport(0,0,1,1)']);
});

test('clear() is not clipped by a pass that masked colour or set a scissor', () => {
  const { gl, calls } = fakeGl();
  const s = new GLState(gl);
  s.apply({ colorWrite: false, scissor: [0, 0, 8, 8] });
  calls.length = 0;
  s.clear(null, 0, 0, 0, 1, true);
  expect(calls).toEqual(['colorMask(true,true,true,true)', 'disable(4)', 'clearColor(0,0,0,1)', 'clear(48)']);
});
