import { LoadError } from '../errors.ts';
import { decodeText } from './decode.ts';
import { parseObj, type ObjMesh } from './obj.ts';

/**
 * Fetches and parses an OBJ model.
 *
 * @param url Where the model is; its last path segment (without query or fragment) names the
 *   file in parse error messages.
 * @param fetchImpl The fetch to use (tests pass a fake).
 * The file may be UTF-8 (or ASCII) or UTF-16 of either byte order; see `decode.ts`.
 *
 * @throws {LoadError} when the request fails, the server answers other than 2xx, the answer
 *   is an HTML page (static servers often answer a missing file with their index page), or it
 *   is UTF-32 text.
 * @throws {ObjParseError} when the text is not a valid OBJ file.
 */
export async function loadObj(url: string, fetchImpl: typeof fetch = fetch): Promise<ObjMesh> {
  let response: Response;
  try {
    response = await fetchImpl(url);
  } catch (err) {
    throw new LoadError(url, `Could not fetch the model at ${url}: ${describe(err)}`);
  }
  if (!response.ok) {
    const status = `${response.status} ${response.statusText ?? ''}`.trim();
    throw new LoadError(
      url,
      `Could not fetch the model at ${url}: the server answered HTTP ${status}.`,
    );
  }
  let bytes: Uint8Array;
  try {
    bytes = new Uint8Array(await response.arrayBuffer());
  } catch (err) {
    throw new LoadError(url, `Could not read the model at ${url}: ${describe(err)}`);
  }
  // Bytes, not response.text(): that reads UTF-8 whatever the file is.
  const text = decodeText(bytes, url);
  if (isHtmlType(response) || looksLikeHtml(text)) {
    throw new LoadError(
      url,
      `The model at ${url} is not an OBJ file (got an HTML page); check the path, since servers ` +
        'often answer a missing file with a page.',
    );
  }
  return parseObj(text, fileName(url));
}

function isHtmlType(response: Response): boolean {
  const type = response.headers?.get('content-type') ?? '';
  return type.trim().toLowerCase().startsWith('text/html');
}

function describe(err: unknown): string {
  if (err instanceof Error) return err.message || err.name;
  return String(err);
}

/** Whether the first character after blanks (and a BOM) is `<`; OBJ text never starts so. */
function looksLikeHtml(text: string): boolean {
  for (let i = 0; i < text.length; i++) {
    const c = text.charCodeAt(i);
    if (c <= 32 || c === 0xfeff) continue;
    return c === 60; // '<'
  }
  return false;
}

/** The last path segment of `url`, without query or fragment; the whole url if that is empty. */
function fileName(url: string): string {
  let end = url.length;
  const q = url.indexOf('?');
  if (q >= 0) end = q;
  const h = url.indexOf('#');
  if (h >= 0 && h < end) end = h;
  const path = url.slice(0, end);
  const name = path.slice(path.lastIndexOf('/') + 1);
  return name === '' ? url : name;
}
