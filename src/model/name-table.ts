/**
 * Numbers the distinct strings it is shown, in order of first appearance, reading them where
 * they lie in a longer text: a string seen before costs a hash over its characters and one
 * comparison, and makes no new string. The OBJ reader numbers group names and materials with
 * it, so a file with a `g` line per face (or a million repeats of one) costs a probe per line.
 */
export class NameTable {
  /** The strings, by number. */
  readonly names: string[] = [];
  /** Open addressing with linear probing: number + 1 per slot, 0 when empty; at most half full. */
  private slots = new Int32Array(64);
  /** Per number: the string's hash, so growing the table reads no string again. */
  private hashes = new Int32Array(32);
  /** The slot {@link probe} stopped at: the string's, or the empty one where it would go. */
  private slot = 0;

  /** The number of the string s[a, b), numbering it if it is new. */
  idOf(s: string, a: number, b: number): number {
    const h = hash(s, a, b);
    const found = this.probe(s, a, b, h);
    if (found >= 0) return found;
    const id = this.names.length;
    this.names.push(s.slice(a, b));
    if (id === this.hashes.length) {
      const grown = new Int32Array(2 * id);
      grown.set(this.hashes);
      this.hashes = grown;
    }
    this.hashes[id] = h;
    this.slots[this.slot] = id + 1;
    if (2 * this.names.length > this.slots.length) this.grow();
    return id;
  }

  /** The number of `name`, or -1 if it was never shown. */
  find(name: string): number {
    return this.probe(name, 0, name.length, hash(name, 0, name.length));
  }

  private probe(s: string, a: number, b: number, h: number): number {
    const len = b - a;
    const { names, slots, hashes } = this;
    const mask = slots.length - 1;
    let slot = h & mask;
    for (let e = slots[slot]; e !== 0; e = slots[slot]) {
      if (hashes[e - 1] === h && names[e - 1].length === len && s.startsWith(names[e - 1], a)) return e - 1;
      slot = (slot + 1) & mask;
    }
    this.slot = slot;
    return -1;
  }

  private grow(): void {
    const slots = new Int32Array(2 * this.slots.length);
    const mask = slots.length - 1;
    for (let k = 0; k < this.names.length; k++) {
      let j = this.hashes[k] & mask;
      while (slots[j] !== 0) j = (j + 1) & mask;
      slots[j] = k + 1;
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
