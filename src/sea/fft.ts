/**
 * A complex 2-D FFT of an n × n grid (n a power of two) on the CPU, in double precision, for the
 * wind sea's cascades (src/sea/wind-sea.ts): the twiddles and the bit reversal are tabled once,
 * so a transform allocates nothing. Unnormalised; `sign` +1 is the synthesis
 * f(x_j) = Σ_m F_m·e^{+2πi·m·j/n} the wind sea uses, −1 the analysis.
 */
export class Fft2 {
  readonly n: number;
  private readonly rev: Uint32Array;
  private readonly cos: Float64Array;
  private readonly sin: Float64Array;
  private readonly rowRe: Float64Array;
  private readonly rowIm: Float64Array;

  constructor(n: number) {
    if (!Number.isInteger(Math.log2(n)) || n < 2) throw new RangeError(`Fft2: n must be a power of two ≥ 2 (got ${n}).`);
    this.n = n;
    const bits = Math.log2(n);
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
    this.rowRe = new Float64Array(n);
    this.rowIm = new Float64Array(n);
  }

  /** In place: re/im are row-major n×n (index j·n + i). */
  transform(re: Float64Array, im: Float64Array, sign: 1 | -1): void {
    const n = this.n;
    const rr = this.rowRe, ri = this.rowIm;
    for (let j = 0; j < n; j++) {
      const o = j * n;
      for (let i = 0; i < n; i++) {
        rr[i] = re[o + i]!;
        ri[i] = im[o + i]!;
      }
      this.line(rr, ri, sign);
      for (let i = 0; i < n; i++) {
        re[o + i] = rr[i]!;
        im[o + i] = ri[i]!;
      }
    }
    for (let i = 0; i < n; i++) {
      for (let j = 0; j < n; j++) {
        rr[j] = re[j * n + i]!;
        ri[j] = im[j * n + i]!;
      }
      this.line(rr, ri, sign);
      for (let j = 0; j < n; j++) {
        re[j * n + i] = rr[j]!;
        im[j * n + i] = ri[j]!;
      }
    }
  }

  /** One line: bit reversal, then radix-2 butterflies with the tabled twiddles. */
  private line(re: Float64Array, im: Float64Array, sign: 1 | -1): void {
    const n = this.n;
    const rev = this.rev;
    for (let i = 0; i < n; i++) {
      const j = rev[i]!;
      if (i < j) {
        const tr = re[i]!, ti = im[i]!;
        re[i] = re[j]!;
        im[i] = im[j]!;
        re[j] = tr;
        im[j] = ti;
      }
    }
    for (let half = 1; half < n; half *= 2) {
      const step = n / (2 * half);
      for (let s = 0; s < n; s += 2 * half) {
        for (let k = 0; k < half; k++) {
          const wr = this.cos[k * step]!;
          const wi = sign * this.sin[k * step]!;
          const a = s + k, b = a + half;
          const br = re[b]!, bi = im[b]!;
          const tr = br * wr - bi * wi;
          const ti = br * wi + bi * wr;
          re[b] = re[a]! - tr;
          im[b] = im[a]! - ti;
          re[a] = re[a]! + tr;
          im[a] = im[a]! + ti;
        }
      }
    }
  }
}
