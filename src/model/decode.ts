/**
 * An OBJ file's bytes as text. OBJ has no encoding of its own; files are ASCII or UTF-8, but
 * some Windows tools save UTF-16, which read as UTF-8 is every other byte a NUL (and failed as
 * "the z coordinate … is '.'"). The byte-order mark says which, and without one a NUL in the
 * first two bytes does: OBJ text starts with an ASCII character.
 */
import { LoadError } from '../errors.ts';

/** The encodings read: what the byte-order mark (or its absence) said. */
export type TextEncodingName = 'utf-8' | 'utf-16le' | 'utf-16be';

/**
 * The encoding of `bytes`, or a LoadError naming one that is not read (UTF-32). `url` names
 * the file in the error.
 */
export function sniffEncoding(bytes: Uint8Array, url: string): TextEncodingName {
  const [b0, b1, b2, b3] = bytes;
  // UTF-32's marks first: FF FE 00 00 also starts like UTF-16LE's.
  if ((b0 === 0xff && b1 === 0xfe && b2 === 0 && b3 === 0) || (b0 === 0 && b1 === 0 && b2 === 0xfe && b3 === 0xff)) {
    throw new LoadError(url, `The model at ${url} is UTF-32 text, which is not read; save it as UTF-8.`);
  }
  if (b0 === 0xff && b1 === 0xfe) return 'utf-16le';
  if (b0 === 0xfe && b1 === 0xff) return 'utf-16be';
  if (bytes.length >= 2 && b0 !== 0 && b1 === 0) return 'utf-16le';
  if (bytes.length >= 2 && b0 === 0 && b1 !== 0) return 'utf-16be';
  return 'utf-8';
}

/** Decodes `bytes` as {@link sniffEncoding} says; a byte-order mark is dropped. */
export function decodeText(bytes: Uint8Array, url: string): string {
  const encoding = sniffEncoding(bytes, url);
  if (encoding !== 'utf-16be') return new TextDecoder(encoding).decode(bytes);
  // Swapped into little-endian: every browser's TextDecoder reads that, not all read BE.
  const swapped = new Uint8Array(bytes.length & ~1);
  for (let i = 0; i + 1 < bytes.length; i += 2) {
    swapped[i] = bytes[i + 1];
    swapped[i + 1] = bytes[i];
  }
  return new TextDecoder('utf-16le').decode(swapped);
}
