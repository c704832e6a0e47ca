/**
 * Which patches of the sea grid to draw this frame: a quadtree over world space (CDLOD, Strugar
 * 2009). Every node is the same P×P-quad patch, scaled; a node is drawn whole where the next finer
 * level is not needed, else split. Nodes lie on a world lattice of their own size, so vertices
 * never swim as the camera moves or turns; the vertex shader morphs each vertex toward the next
 * coarser lattice as its distance approaches its level's range, so neighbouring levels meet
 * without cracks. Nodes outside the view frustum are skipped. Nodes that cross the plane
 * through the eye are not drawn whole: only their triangles that are not wholly behind the eye
 * go into a small index list. Pure TypeScript (no GL), so tests can run it directly.
 */
export interface SeaGridConfig {
  /** Quads per patch side. */
  patch: number;
  /** Size of the finest node (m). */
  leafSizeM: number;
  /** Levels: leaf … leaf·2^(levels−1). */
  levels: number;
  /** A level is drawn out to rangeFactor × its node size from the eye. */
  rangeFactor: number;
  /** Morphing toward the coarser level starts at this fraction of the range. */
  morphStart: number;
  /** Bound on the surface's height (m), for bounding boxes. */
  maxWaveM: number;
  /** Bound on how far a vertex moves sideways (m): the wind sea's chop. */
  maxShiftM: number;
  /** Most nodes drawn whole, and most eye-plane nodes, per frame. */
  maxNodes: number;
  maxSplitNodes: number;
}

/** The grid for a quality profile's patch size (QualityProfile.seaPatch). */
export function seaGridConfig(patch: number): SeaGridConfig {
  return {
    patch,
    leafSizeM: 8,
    levels: 12,
    // Above 2√2: then a node's neighbours are never more than one level coarser.
    rangeFactor: 3,
    morphStart: 0.6,
    maxWaveM: 1.5,
    maxShiftM: 0,
    maxNodes: 512,
    maxSplitNodes: 16,
  };
}

export interface SeaSelection {
  /** Render origin: world x, z that node positions are relative to (a multiple of the root size). */
  originX: number;
  originZ: number;
  /** Per node drawn whole: x, z relative to the origin (m), size (m), level. */
  nodes: Float32Array;
  nodeCount: number;
  /** Per eye-plane node (slot): x, z, size, level. */
  splitNodes: Float32Array;
  splitCount: number;
  /** Triangle indices into the slot grid: slot·(P+1)² + j·(P+1) + i. */
  splitIndices: Uint16Array;
  splitIndexCount: number;
  /** Triangles drawn in all. */
  triangles: number;
  /** Nodes left out for want of room (maxNodes): a hole in the sea if ever > 0. */
  dropped: number;
}

export function createSelection(cfg: SeaGridConfig): SeaSelection {
  const tris = cfg.patch * cfg.patch * 2;
  return {
    originX: 0,
    originZ: 0,
    nodes: new Float32Array(cfg.maxNodes * 4),
    nodeCount: 0,
    splitNodes: new Float32Array(cfg.maxSplitNodes * 4),
    splitCount: 0,
    splitIndices: new Uint16Array(cfg.maxSplitNodes * tris * 3),
    splitIndexCount: 0,
    triangles: 0,
    dropped: 0,
  };
}

/** What the selection needs of the camera. */
export interface SeaCamera {
  eye: ArrayLike<number>; // world
  /** Unit view direction (world). */
  dir: ArrayLike<number>;
  /** Frustum planes in world space (mat4.frustumPlanes order), a·x + b·y + c·z + d ≥ 0 inside. */
  planes: ArrayLike<number>;
}

export function rangeOf(cfg: SeaGridConfig, level: number): number {
  return cfg.rangeFactor * cfg.leafSizeM * 2 ** level;
}

/** Fills `out` for this camera. No allocation. */
export function selectSea(cfg: SeaGridConfig, cam: SeaCamera, out: SeaSelection): void {
  const root = cfg.leafSizeM * 2 ** (cfg.levels - 1);
  const ex = cam.eye[0], ey = cam.eye[1], ez = cam.eye[2];
  const ox = Math.floor(ex / root) * root;
  const oz = Math.floor(ez / root) * root;
  out.originX = ox;
  out.originZ = oz;
  out.nodeCount = 0;
  out.splitCount = 0;
  out.splitIndexCount = 0;
  out.triangles = 0;
  out.dropped = 0;
  // One scratch context reused every frame: the selection allocates nothing.
  const ctx = scratch;
  ctx.cfg = cfg;
  ctx.cam = cam;
  ctx.out = out;
  ctx.ex = ex - ox;
  ctx.ey = ey;
  ctx.ez = ez - oz;
  ctx.ox = ox;
  ctx.oz = oz;
  for (let j = -1; j <= 1; j++) for (let i = -1; i <= 1; i++) visit(ctx, i * root, j * root, cfg.levels - 1);
}

interface Ctx {
  cfg: SeaGridConfig;
  cam: SeaCamera;
  out: SeaSelection;
  /** Eye relative to the origin. */
  ex: number;
  ey: number;
  ez: number;
  ox: number;
  oz: number;
}

const scratch = { ex: 0, ey: 0, ez: 0, ox: 0, oz: 0 } as Ctx;

function visit(c: Ctx, x: number, z: number, level: number): void {
  const { cfg } = c;
  const size = cfg.leafSizeM * 2 ** level;
  const a = cfg.maxWaveM;
  if (!boxInFrustum(c, x, z, size, a)) return;
  if (level > 0) {
    // Nearest point of the node's box to the eye.
    const dx = Math.max(x - c.ex, 0, c.ex - (x + size));
    const dz = Math.max(z - c.ez, 0, c.ez - (z + size));
    const dy = Math.max(Math.abs(c.ey) - a, 0);
    if (Math.sqrt(dx * dx + dy * dy + dz * dz) <= rangeOf(cfg, level - 1)) {
      const h = size / 2;
      visit(c, x, z, level - 1);
      visit(c, x + h, z, level - 1);
      visit(c, x, z + h, level - 1);
      visit(c, x + h, z + h, level - 1);
      return;
    }
  }
  if (boxInFrontOfEye(c, x, z, size, a)) emitWhole(c, x, z, size, level);
  else emitSplit(c, x, z, size, level);
}

function boxInFrustum(c: Ctx, x: number, z: number, size: number, a: number): boolean {
  const p = c.cam.planes;
  // World-space box: the plane's positive vertex test.
  const m = c.cfg.maxShiftM;
  const wx0 = x + c.ox - m, wx1 = wx0 + size + 2 * m, wz0 = z + c.oz - m, wz1 = wz0 + size + 2 * m;
  for (let k = 0; k < 6; k++) {
    const nx = p[k * 4], ny = p[k * 4 + 1], nz = p[k * 4 + 2], d = p[k * 4 + 3];
    const px = nx >= 0 ? wx1 : wx0;
    const py = ny >= 0 ? a : -a;
    const pz = nz >= 0 ? wz1 : wz0;
    if (nx * px + ny * py + nz * pz + d < 0) return false;
  }
  return true;
}

/** Signed distance along the view direction from the eye (relative coordinates). */
function ahead(c: Ctx, x: number, y: number, z: number): number {
  const d = c.cam.dir;
  return (x - c.ex) * d[0] + (y - c.ey) * d[1] + (z - c.ez) * d[2];
}

function boxInFrontOfEye(c: Ctx, x: number, z: number, size: number, a: number): boolean {
  const d = c.cam.dir;
  const m = c.cfg.maxShiftM;
  // The box's vertex least ahead of the eye (the box widened by the chop).
  const px = d[0] >= 0 ? x - m : x + size + m;
  const py = d[1] >= 0 ? -a : a;
  const pz = d[2] >= 0 ? z - m : z + size + m;
  return ahead(c, px, py, pz) >= 0;
}

function emitWhole(c: Ctx, x: number, z: number, size: number, level: number): void {
  const o = c.out;
  if (o.nodeCount >= c.cfg.maxNodes) {
    o.dropped++;
    return;
  }
  const k = o.nodeCount * 4;
  o.nodes[k] = x;
  o.nodes[k + 1] = z;
  o.nodes[k + 2] = size;
  o.nodes[k + 3] = level;
  o.nodeCount++;
  o.triangles += c.cfg.patch * c.cfg.patch * 2;
}

/** Keeps each triangle of which any vertex, at any height within ±maxWave, can be ahead of the eye. */
function emitSplit(c: Ctx, x: number, z: number, size: number, level: number): void {
  const o = c.out;
  const { patch: n, maxWaveM: a } = c.cfg;
  // Out of slots (a tall sea's boxes straddle the eye's plane more often): drawn whole. The
  // GPU clips what lies behind the eye; the split only saves drawing it.
  if (o.splitCount >= c.cfg.maxSplitNodes) {
    emitWhole(c, x, z, size, level);
    return;
  }
  const slot = o.splitCount++;
  o.splitNodes[slot * 4] = x;
  o.splitNodes[slot * 4 + 1] = z;
  o.splitNodes[slot * 4 + 2] = size;
  o.splitNodes[slot * 4 + 3] = level;
  const s = size / n;
  // A vertex moves up to a vertically and maxShiftM sideways: that far behind may come ahead.
  const slack = a * Math.abs(c.cam.dir[1]) + c.cfg.maxShiftM;
  const row = n + 1;
  const base = slot * row * row;
  const idx = o.splitIndices;
  for (let j = 0; j < n; j++) {
    for (let i = 0; i < n; i++) {
      // The quad's corners, ahead-distances at height 0; a corner can be ahead if > −slack.
      const a00 = ahead(c, x + i * s, 0, z + j * s) > -slack;
      const a10 = ahead(c, x + (i + 1) * s, 0, z + j * s) > -slack;
      const a01 = ahead(c, x + i * s, 0, z + (j + 1) * s) > -slack;
      const a11 = ahead(c, x + (i + 1) * s, 0, z + (j + 1) * s) > -slack;
      const v00 = base + j * row + i, v10 = v00 + 1, v01 = v00 + row, v11 = v01 + 1;
      // The same split as the patch's index buffer: (00, 01, 11) and (00, 11, 10), counter-clockwise from above.
      if (a00 || a01 || a11) {
        idx[o.splitIndexCount++] = v00;
        idx[o.splitIndexCount++] = v01;
        idx[o.splitIndexCount++] = v11;
        o.triangles++;
      }
      if (a00 || a11 || a10) {
        idx[o.splitIndexCount++] = v00;
        idx[o.splitIndexCount++] = v11;
        idx[o.splitIndexCount++] = v10;
        o.triangles++;
      }
    }
  }
}

/** The patch's triangles, (P+1)² vertices, split the same way as emitSplit. */
export function patchIndices(n: number, slots = 1): Uint16Array {
  const row = n + 1;
  const out = new Uint16Array(slots * n * n * 6);
  let k = 0;
  for (let s = 0; s < slots; s++) {
    const base = s * row * row;
    for (let j = 0; j < n; j++) {
      for (let i = 0; i < n; i++) {
        const v00 = base + j * row + i, v10 = v00 + 1, v01 = v00 + row, v11 = v01 + 1;
        out[k++] = v00; out[k++] = v01; out[k++] = v11;
        out[k++] = v00; out[k++] = v11; out[k++] = v10;
      }
    }
  }
  return out;
}
