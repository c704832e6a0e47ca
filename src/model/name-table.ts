/**
 * Numbers the distinct strings it is shown, in order of first appearance, reading them where
 * they lie in a longer text: a string seen before costs a hash over its characters and one
 * comparison, and makes no new string. The OBJ reader numbers group names and materials with
 * it, so a file with a `g` line per face (or a million repeats of one) costs a probe per line.
 */
export class NameTable {
  /** The strings, by number. */
  readonly names: string[] = [];
  /**
   * Open addressing with linear probing, at most half full: per slot, number + 1 (0 when empty)
   * and the string's hash beside it, so a probe reads one place in memory, not three; with
   * hundreds of thousands of names the table is far bigger than the caches.
   */
  private slots = new Int32Array(2 * 64);
  /** The slot {@link probe} stopped at: the string's, or the empty one where it would go. */
  private slot = 0;

  /** The number of the string s[a, b), numbering it if it is new. */
  idOf(s: string, a: number, b: number): number {
    const h = hash(s, a, b);
    const found = this.probe(s, a, b, h);
    if (found >= 0) return found;
    const id = this.names.length;
    this.names.push(s.slice(a, b));
    this.slots[2 * this.slot] = id + 1;
    this.slots[2 * this.slot + 1] = h;
    if (4 * this.names.length > this.slots.length) this.grow();
    return id;
  }

  /** The number of `name`, or -1 if it was never shown. */
  find(name: string): number {
    return this.probe(name, 0, name.length, hash(name, 0, name.length));
  }

  private probe(s: string, a: number, b: number, h: number): number {
    const len = b - a;
    const { names, slots } = this;
    const mask = (slots.length >> 1) - 1;
    let slot = h & mask;
    for (let e = slots[2 * slot]; e !== 0; e = slots[2 * slot]) {
      if (slots[2 * slot + 1] === h && names[e - 1].length === len && s.startsWith(names[e - 1], a)) return e - 1;
      slot = (slot + 1) & mask;
    }
    this.slot = slot;
    return -1;
  }

  /** Twice the slots; the old table is read in order, so only the writes land at random. */
  private grow(): void {
    const old = this.slots;
    const slots = new Int32Array(2 * old.length);
    const mask = (slots.length >> 1) - 1;
    for (let k = 0; k < old.length; k += 2) {
      if (old[k] === 0) continue;
      let j = old[k + 1] & mask;
      while (slots[2 * j] !== 0) j = (j + 1) & mask;
      slots[2 * j] = old[k];
      slots[2 * j + 1] = old[k + 1];
    }
    this.slots = slots;
  }
}

/** FNV-1a over the UTF-16 code units of s[a, b), with a final mix for the low bits. */
function hash(s: string, a: number, b: number): number {
  let h = 0x811c9dc5 | 0;
  for (let i = a; i < b; i++) h = Math.imul(h ^ s.charCodeAt(i), 0x01000193);
  return h ^ (h >>> 15);
}
