/**
 * Decimal numbers as OBJ files write them, read without allocating: the scanner's number
 * reader (`obj-scanner.ts`), apart because it is the one piece of numerics in it.
 */

// 10^0 … 10^22 are exact doubles, so m·10^k and m/10^k are correctly rounded for m < 2^53.
const POW10 = [
  1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16,
  1e17, 1e18, 1e19, 1e20, 1e21, 1e22,
];

const CH_PLUS = 43;
const CH_MINUS = 45;
const CH_DOT = 46;
const CH_0 = 48;
const CH_9 = 57;
const CH_E = 69;
const CH_e = 101;

/**
 * The decimal number s[a, b) (`[+-]digits[.digits][(e|E)[+-]digits]`, digits allowed on either
 * side of the point but not missing on both), or NaN if it is not one. Hex, `Infinity`, `1_0`
 * and other forms `Number()` would accept are rejected.
 */
export function parseDecimal(s: string, a: number, b: number): number {
  let i = a;
  let neg = false;
  let c = i < b ? s.charCodeAt(i) : 0;
  if (c === CH_PLUS || c === CH_MINUS) {
    neg = c === CH_MINUS;
    i++;
  }
  let mant = 0;
  let sig = 0; // significant digits kept in mant
  let exp = 0;
  let digits = 0;
  for (; i < b; i++) {
    c = s.charCodeAt(i);
    if (c < CH_0 || c > CH_9) break;
    digits++;
    if (mant !== 0 || c !== CH_0) {
      mant = mant * 10 + (c - CH_0);
      sig++;
    }
  }
  if (i < b && s.charCodeAt(i) === CH_DOT) {
    for (i++; i < b; i++) {
      c = s.charCodeAt(i);
      if (c < CH_0 || c > CH_9) break;
      digits++;
      if (mant !== 0 || c !== CH_0) {
        mant = mant * 10 + (c - CH_0);
        sig++;
      }
      exp--;
    }
  }
  if (digits === 0) return NaN;
  if (i < b && (s.charCodeAt(i) === CH_E || s.charCodeAt(i) === CH_e)) {
    i++;
    let eneg = false;
    c = i < b ? s.charCodeAt(i) : 0;
    if (c === CH_PLUS || c === CH_MINUS) {
      eneg = c === CH_MINUS;
      i++;
    }
    const e0 = i;
    let e = 0;
    for (; i < b; i++) {
      c = s.charCodeAt(i);
      if (c < CH_0 || c > CH_9) break;
      if (e < 100000) e = e * 10 + (c - CH_0);
    }
    if (i === e0) return NaN;
    exp += eneg ? -e : e;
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
