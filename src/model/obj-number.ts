/**
 * Decimal numbers as OBJ files write them, read without allocating: the scanner's number
 * reader (`obj-scanner.ts`), apart because it is the one piece of numerics in it.
 */

import { CH_0, CH_9, CH_DOT, CH_E, CH_MINUS, CH_PLUS, CH_e } from './obj-chars.ts';

// 10^0 … 10^22 are exact doubles, so m·10^k and m/10^k are correctly rounded for m < 2^53.
const POW10 = [
  1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16,
  1e17, 1e18, 1e19, 1e20, 1e21, 1e22,
];


/**
 * The decimal number s[a, b) (`[+-]digits[.digits][(e|E)[+-]digits]`, digits allowed on either
 * side of the point but not missing on both), or NaN if it is not one. Hex, `Infinity`, `1_0`
 * and other forms `Number()` would accept are rejected.
 */
export function parseDecimal(s: string, a: number, b: number): number {
  let i = a;
  const neg = i < b && s.charCodeAt(i) === CH_MINUS;
  if (neg || (i < b && s.charCodeAt(i) === CH_PLUS)) i++;
  run.mant = run.sig = run.count = 0;
  i = digitRun(s, i, b, true);
  const whole = run.count;
  let exp = 0;
  if (i < b && s.charCodeAt(i) === CH_DOT) {
    i = digitRun(s, i + 1, b, true);
    exp = -(run.count - whole);
  }
  if (run.count === 0) return NaN;
  const { mant, sig } = run;
  if (i < b && (s.charCodeAt(i) === CH_E || s.charCodeAt(i) === CH_e)) {
    i++;
    const eneg = i < b && s.charCodeAt(i) === CH_MINUS;
    if (eneg || (i < b && s.charCodeAt(i) === CH_PLUS)) i++;
    run.mant = run.sig = run.count = 0;
    i = digitRun(s, i, b, false);
    if (run.count === 0) return NaN;
    exp += eneg ? -run.mant : run.mant;
  }
  if (i !== b) return NaN;
  if (mant === 0) return neg ? -0 : 0;
  if (sig <= 15 && exp >= -22 && exp <= 22) {
    // Clinger's fast path: one correctly rounded operation on exact operands.
    const x = exp < 0 ? mant / POW10[-exp] : mant * POW10[exp];
    return neg ? -x : x;
  }
  return parseFloat(s.slice(a, b));
}

/** What digitRun read: the value so far, its significant digits, and all digits. */
const run = { mant: 0, sig: 0, count: 0 };

/**
 * Reads the digits of s from i (before b) into `run` and returns where they end. `significant`:
 * leading zeros do not count in `sig` (a mantissa); else the value stops growing past 10^5
 * (an exponent, whose size beyond that only means overflow or zero).
 */
function digitRun(s: string, i: number, b: number, significant: boolean): number {
  for (; i < b; i++) {
    const c = s.charCodeAt(i);
    if (c < CH_0 || c > CH_9) break;
    run.count++;
    if (significant) {
      if (run.mant !== 0 || c !== CH_0) {
        run.mant = run.mant * 10 + (c - CH_0);
        run.sig++;
      }
    } else if (run.mant < 100000) {
      run.mant = run.mant * 10 + (c - CH_0);
    }
  }
  return i;
}
