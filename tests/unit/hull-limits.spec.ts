import { test, expect } from '@playwright/test';
import { hullFromBounds } from '../../src/sim/hull.ts';

// A model's box that cannot be a hull is refused saying what is wrong, and, where the numbers
// point to it, what probably went wrong on the way out of the modeller (src/sim/hull.ts).

const box = (min: number[], max: number[]) => () => hullFromBounds({ min, max });

test.describe('a hull the water cannot carry', () => {
  test('a boat modelled in millimetres, centimetres or inches is told which units fit, and by what to scale it', () => {
    // 4.6 m in millimetres: only millimetres make it a boat.
    expect(box([-900, -300, -2300], [900, 600, 2300])).toThrow(/4600 m long \(along z\); it must be 1–30 m; if it is in millimetres \(×0\.001: 4\.6 m\), scale it to metres$/);
    // 460 units: centimetres (4.6 m) or inches (11.7 m) would both do.
    expect(box([-90, -30, -230], [90, 60, 230])).toThrow(/460 m long.*centimetres \(×0\.01: 4\.6 m\) or inches \(×0\.0254: 11\.7 m\)/);
    // A 15-foot boat modelled in inches, 180 units long: inches fit (4.57 m), and so do centimetres.
    expect(box([-36, -12, -90], [36, 24, 90])).toThrow(/180 m long.*centimetres \(×0\.01: 1\.8 m\) or inches \(×0\.0254: 4\.57 m\)/);
    // A ship far too long in any unit gets no hint.
    expect(box([-1e6, -1, -5e6], [1e6, 1, 5e6])).toThrow(/10000000 m long \(along z\); it must be 1–30 m$/);
  });

  test('a boat turned on its side or exported with z up is told so', () => {
    // Bow along x: 4.6 m across x, 1.8 m along z.
    expect(box([-2.3, -0.3, -0.9], [2.3, 0.6, 0.9])).toThrow(/4\.6 m wide \(along x\) for 1\.8 m of length.*; it is longer along x \(4\.6 m\) than along z \(1\.8 m\): its bow must point to −z \(turn it a quarter about y\)$/);
    // Exported z up: the length stands along y, the beam along x, the 0.9 m height along z.
    expect(box([-0.9, -2.3, -0.3], [0.9, 2.3, 0.6])).toThrow(/0\.9 m long \(along z\); it must be 1–30 m; it is longest along y \(4\.6 m\) and shortest along z \(0\.9 m\): was it exported with z up\? Its bow must point to −z with y up$/);
    // A 6 m boat exported z up, 1.2 m tall: long enough along z, but far too wide for it.
    expect(box([-1.2, -3, -0.4], [1.2, 3, 0.8])).toThrow(/2\.4 m wide \(along x\) for 1\.2 m of length.*was it exported with z up\?/);
    // Too short along z, and the length stands along y.
    expect(box([-0.3, -0.2, -0.3], [0.3, 4.4, 0.3])).toThrow(/0\.6 m long \(along z\); it must be 1–30 m; it is longest along y \(4\.6 m\)/);
  });

  test('a sailing boat whose mast stands tallest is not told it was exported with z up', () => {
    // 6 m long, 2 m of beam, a 9 m mast and a 1.5 m keel: too deep for its length, nothing else.
    expect(box([-1, -1.5, -3], [1, 9, 3])).toThrow(/reaches 1\.5 m below the waterline \(y = 0\) for 6 m of length; the draft can be at most a fifth of the length$/);
  });

  test('a hull of the right proportions is taken, and no hint is added to a plain mistake', () => {
    expect(hullFromBounds({ min: [-0.9, -0.3, -2.3], max: [0.9, 0.6, 2.3] }).draftM).toBeCloseTo(0.3, 6);
    // Too deep for its length, but longest along z: the draft alone is named.
    expect(box([-0.9, -1.5, -2.3], [0.9, 0.6, 2.3])).toThrow(/reaches 1\.5 m below the waterline \(y = 0\) for 4\.6 m of length; the draft can be at most a fifth of the length$/);
  });
});
