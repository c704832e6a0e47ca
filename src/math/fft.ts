/**
 * The project's one CPU FFT: a complex 2-D transform of an n × n grid (n a power of two) in
 * double precision, used by the wind sea's cascades (src/sea/) and by the dispersive step's CPU
 * twin (src/sim/spectral-reference.ts), which the physics tests run in Node. Twiddles and the
 * bit reversal are tabled once, so a transform allocates nothing. Unnormalised; `sign` +1 is the
 * synthesis f(x_j) = Σ_m F_m·e^{+2πi·m·j/n}, −1 the analysis.
 *
 * ```ts
 * const fft = new Fft2(256);
 * fft.transform(re, im, -1); // re/im: Float64Array(256 * 256), row-major (index j·n + i)
 * ```
 *
 * The rows are transformed one by one in place; the columns in blocks, each butterfly running
 * along a block's stretch of rows, so memory is read in order (gathering eight columns at a time
 * into lines, transforming those and putting them back took twice as long at 512²).
 */
/** Columns transformed together: 32 doubles (256 bytes) of each row, 256 KB of a 512² grid. */
const BLOCK = 32;

export class Fft2 {
  readonly n: number;
  private readonly rev: Uint32Array;
  private readonly cos: Float64Array;
  private readonly sin: Float64Array;

  constructor(n: number) {
    if (!Number.isInteger(n) || n < 2 || (n & (n - 1)) !== 0) throw new RangeError(`Fft2: n must be a power of two ≥ 2 (got ${n}).`);
    this.n = n;
    const bits = Math.round(Math.log2(n));
    this.rev = new Uint32Array(n);
    for (let i = 0; i < n; i++) {
      let r = 0;
      for (let b = 0; b < bits; b++) r |= ((i >> b) & 1) << (bits - 1 - b);
      this.rev[i] = r;
    }
    this.cos = new Float64Array(n / 2);
    this.sin = new Float64Array(n / 2);
    for (let k = 0; k < n / 2; k++) {
      this.cos[k] = Math.cos((2 * Math.PI * k) / n);
      this.sin[k] = Math.sin((2 * Math.PI * k) / n);
    }
  }

  /** In place: re/im are row-major n×n (index j·n + i). */
  transform(re: Float64Array, im: Float64Array, sign: 1 | -1): void {
    const n = this.n;
    for (let j = 0; j < n; j++) this.row(re, im, j * n, sign);
    this.columns(re, im, sign);
  }

  /**
   * One line at offset `o`: bit reversal, a radix-2 stage where log2 n is odd, then radix-4
   * passes (two radix-2 stages each, with half the loads and stores) with the tabled twiddles.
   */
  private row(re: Float64Array, im: Float64Array, o: number, sign: 1 | -1): void {
    const n = this.n, rev = this.rev, cos = this.cos, sin = this.sin;
    for (let i = 0; i < n; i++) {
      const j = rev[i]!;
      if (i < j) {
        const a = o + i, b = o + j;
        const tr = re[a]!, ti = im[a]!;
        re[a] = re[b]!;
        im[a] = im[b]!;
        re[b] = tr;
        im[b] = ti;
      }
    }
    let len = 1;
    if (Math.round(Math.log2(n)) % 2 === 1) {
      for (let a = o; a < o + n; a += 2) {
        const br = re[a + 1]!, bi = im[a + 1]!, ar = re[a]!, ai = im[a]!;
        re[a] = ar + br;
        im[a] = ai + bi;
        re[a + 1] = ar - br;
        im[a + 1] = ai - bi;
      }
      len = 2;
    }
    // Groups of 4·len from four of len: W_{2len}^k on the first stage, W_{4len}^k and
    // W_{4len}^(k+len) = W_{4len}^k·(sign·i) on the second.
    for (; len < n; len *= 4) {
      const s1 = n / (2 * len), s2 = n / (4 * len);
      for (let g = o; g < o + n; g += 4 * len) {
        for (let k = 0; k < len; k++) {
          const w1r = cos[k * s1]!, w1i = sign * sin[k * s1]!;
          const w2r = cos[k * s2]!, w2i = sign * sin[k * s2]!;
          const i0 = g + k, i1 = i0 + len, i2 = i1 + len, i3 = i2 + len;
          const a1r = re[i1]!, a1i = im[i1]!, a3r = re[i3]!, a3i = im[i3]!;
          const t1r = a1r * w1r - a1i * w1i, t1i = a1r * w1i + a1i * w1r;
          const t3r = a3r * w1r - a3i * w1i, t3i = a3r * w1i + a3i * w1r;
          const a0r = re[i0]!, a0i = im[i0]!, a2r = re[i2]!, a2i = im[i2]!;
          const b0r = a0r + t1r, b0i = a0i + t1i, b1r = a0r - t1r, b1i = a0i - t1i;
          const b2r = a2r + t3r, b2i = a2i + t3i, b3r = a2r - t3r, b3i = a2i - t3i;
          const u2r = b2r * w2r - b2i * w2i, u2i = b2r * w2i + b2i * w2r;
          const v3r = b3r * w2r - b3i * w2i, v3i = b3r * w2i + b3i * w2r;
          // (sign·i)·v3
          const u3r = -sign * v3i, u3i = sign * v3r;
          re[i0] = b0r + u2r;
          im[i0] = b0i + u2i;
          re[i2] = b0r - u2r;
          im[i2] = b0i - u2i;
          re[i1] = b1r + u3r;
          im[i1] = b1i + u3i;
          re[i3] = b1r - u3r;
          im[i3] = b1i - u3i;
        }
      }
    }
  }

  /**
   * The columns, a block of BLOCK at a time: the same stages as a row's, each butterfly run along
   * the block's stretch of two or four rows with its twiddle held, so memory is read in order and
   * nothing is gathered (the block's rows stay in cache between stages).
   */
  private columns(re: Float64Array, im: Float64Array, sign: 1 | -1): void {
    const n = this.n, rev = this.rev, cos = this.cos, sin = this.sin;
    const block = Math.min(BLOCK, n);
    for (let c0 = 0; c0 < n; c0 += block) {
      const c1 = c0 + block;
      for (let j = 0; j < n; j++) {
        const r = rev[j]!;
        if (j < r) {
          const a = j * n, b = r * n;
          for (let c = c0; c < c1; c++) {
            const tr = re[a + c]!, ti = im[a + c]!;
            re[a + c] = re[b + c]!;
            im[a + c] = im[b + c]!;
            re[b + c] = tr;
            im[b + c] = ti;
          }
        }
      }
      let len = 1;
      if (Math.round(Math.log2(n)) % 2 === 1) {
        for (let j = 0; j < n; j += 2) {
          const a = j * n, b = a + n;
          for (let c = c0; c < c1; c++) {
            const br = re[b + c]!, bi = im[b + c]!, ar = re[a + c]!, ai = im[a + c]!;
            re[a + c] = ar + br;
            im[a + c] = ai + bi;
            re[b + c] = ar - br;
            im[b + c] = ai - bi;
          }
        }
        len = 2;
      }
      for (; len < n; len *= 4) {
        const s1 = n / (2 * len), s2 = n / (4 * len);
        for (let g = 0; g < n; g += 4 * len) {
          for (let k = 0; k < len; k++) {
            const w1r = cos[k * s1]!, w1i = sign * sin[k * s1]!;
            const w2r = cos[k * s2]!, w2i = sign * sin[k * s2]!;
            const r0 = (g + k) * n, r1 = r0 + len * n, r2 = r1 + len * n, r3 = r2 + len * n;
            for (let c = c0; c < c1; c++) {
              const i0 = r0 + c, i1 = r1 + c, i2 = r2 + c, i3 = r3 + c;
              const a1r = re[i1]!, a1i = im[i1]!, a3r = re[i3]!, a3i = im[i3]!;
              const t1r = a1r * w1r - a1i * w1i, t1i = a1r * w1i + a1i * w1r;
              const t3r = a3r * w1r - a3i * w1i, t3i = a3r * w1i + a3i * w1r;
              const a0r = re[i0]!, a0i = im[i0]!, a2r = re[i2]!, a2i = im[i2]!;
              const b0r = a0r + t1r, b0i = a0i + t1i, b1r = a0r - t1r, b1i = a0i - t1i;
              const b2r = a2r + t3r, b2i = a2i + t3i, b3r = a2r - t3r, b3i = a2i - t3i;
              const u2r = b2r * w2r - b2i * w2i, u2i = b2r * w2i + b2i * w2r;
              const v3r = b3r * w2r - b3i * w2i, v3i = b3r * w2i + b3i * w2r;
              const u3r = -sign * v3i, u3i = sign * v3r;
              re[i0] = b0r + u2r;
              im[i0] = b0i + u2i;
              re[i2] = b0r - u2r;
              im[i2] = b0i - u2i;
              re[i1] = b1r + u3r;
              im[i1] = b1i + u3i;
              re[i3] = b1r - u3r;
              im[i3] = b1i - u3i;
            }
          }
        }
      }
    }
  }
}
