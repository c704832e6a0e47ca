import { test, expect, expectReady } from './fixtures.ts';

test.describe('uniforms through the program reflection', () => {
  test('a misspelled uniform name or a wrong type is an error naming it; one the compiler dropped is ignored', async ({ page, open }) => {
    // The springs' step program: one program whose uniforms the test knows.
    await open({ clock: 'manual', quality: 'low', hud: false, waves: 'springs' });
    await expectReady(page);
    const r = await page.evaluate(() => {
      type P = { use(): P; float(n: string, v: number): P; vec3(n: string, x: number, y: number, z: number): P };
      const wf = window.wakefield as unknown as { gpu: { sim: { stepper: { stepProgram: P } } } };
      const p = wf.gpu.sim.stepper.stepProgram.use();
      return {
        right: wfAttempt(() => p.float('uDt', 1 / 60)),
        misspelled: wfAttempt(() => p.float('uDtt', 1 / 60)),
        wrongType: wfAttempt(() => p.vec3('uDt', 1, 2, 3)),
        // Declared in sim-step.frag but used only by the forcing variant: inactive here.
        dropped: wfAttempt(() => p.float('uKernel', 0)),
      };
    });
    expect(r.right).toBe('accepted');
    expect(r.misspelled).toBe("ShaderError: Program fullscreen.vert + sim-step.frag has no uniform 'uDtt' (is it misspelled?).");
    expect(r.wrongType).toBe("ShaderError: Program fullscreen.vert + sim-step.frag: uniform 'uDt' is a float, not a vec3.");
    expect(r.dropped).toBe('accepted');
  });
});
