/**
 * The OBJ worker: fetches, decodes and parses a model off the page's thread, tells how the
 * download goes, and posts the mesh back with its buffers transferred. One request per worker;
 * the page terminates it to cancel. Started by `read-model.ts`.
 */
import { loadObjWith } from './load.ts';
import { buildObj } from './obj-builder.ts';
import { ObjScanner } from './obj-scanner.ts';
import { meshFromData, meshTransfers } from './mesh-data.ts';
import { findParts, PART } from './parts.ts';
import { sheerPlane } from './sheer-plane.ts';
import { errorToData, type ReadRequest, type WorkerReply } from './obj-worker-messages.ts';

const scope = self as unknown as { onmessage: ((e: MessageEvent<ReadRequest>) => void) | null; postMessage(m: WorkerReply, transfer?: Transferable[]): void };

scope.onmessage = async (e) => {
  const { url, timeoutMs } = e.data;
  try {
    const mesh = await loadObjWith(url, { timeoutMs, onProgress: (progress) => progress.done || scope.postMessage({ type: 'progress', progress }) }, (text, name) =>
      buildObj(new ObjScanner(text, name)),
    );
    // A model without a clip plane gets one made from its hull's sheer, which for a big hull
    // takes a while: made here, it costs the page nothing (render/boat.ts asks sheerPlane).
    const parts = findParts(meshFromData(mesh));
    const transfers = meshTransfers(mesh);
    let sheer: { groups: number[]; plane: ReturnType<typeof sheerPlane> } | undefined;
    if (parts.missing.includes(PART.clipPlane)) {
      const groups = parts.hullGroups.slice();
      const plane = sheerPlane(meshFromData(mesh), groups);
      if (plane) transfers.push(plane.vertices.buffer as ArrayBuffer, plane.indices.buffer as ArrayBuffer);
      sheer = { groups, plane };
    }
    scope.postMessage({ type: 'mesh', mesh, sheer }, transfers);
  } catch (err) {
    scope.postMessage({ type: 'error', error: errorToData(err) });
  }
};
