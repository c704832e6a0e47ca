/**
 * The boat's parts and how a model's groups are matched to them. The renderer styles and moves
 * groups by part, and the water's footprint comes from the outer hull, so these names are the
 * contract between a model and Wakefield; `public/models/boat.obj` uses them as they are.
 */
import type { ObjBounds, ObjMesh } from './obj.ts';

/** The part names, as `public/models/boat.obj` spells its groups. */
export const PART = {
  outerHull: 'outer_hull',
  innerHull: 'inner_hull',
  trim: 'trim',
  motor: 'motor',
  tiller: 'tiller',
  propeller: 'propeller',
  /** Drawn depth-only over the hull's opening, so no water shows inside the boat. */
  clipPlane: 'clip_plane',
} as const;

export type Part = (typeof PART)[keyof typeof PART];

/** Every part, in the order notices list them. */
export const PARTS: readonly Part[] = Object.values(PART);

/** Other first words that mean a part: a Blender user's clip plane is often just `Clip`. */
const ALIASES: readonly [string[], Part][] = [[['clip'], PART.clipPlane]];

/** Each part's words (`outer_hull` → outer, hull), then the aliases. */
const PATTERNS: readonly [string[], Part][] = [...PARTS.map((p): [string[], Part] => [p.split('_'), p]), ...ALIASES];

/**
 * The words of a name, lower case: split at anything that is not a letter or digit, between a
 * lower-case letter and a capital (`OuterHull`), and between letters and digits (`Motor001`).
 */
function words(name: string): string[] {
  const spaced = name
    .replace(/([a-z])([A-Z])/g, '$1 $2')
    .replace(/([A-Za-z])([0-9])/g, '$1 $2')
    .replace(/([0-9])([A-Za-z])/g, '$1 $2');
  return spaced.toLowerCase().split(/[^a-z0-9]+/).filter((w) => w !== '');
}

/**
 * The part a group name stands for, or null. Case is ignored, and so is whatever an exporter
 * adds after the part's name: Blender's `Motor.001` (a duplicate), `Motor_Cube.002` (object and
 * mesh names joined), and spellings such as `Outer Hull`, `OuterHull` or `outerhull`. The name
 * must start with the part's words, so `Boat_Motor` or `trimaran` are not parts.
 */
export function partOf(groupName: string): Part | null {
  const w = words(groupName);
  if (w.length === 0) return null;
  for (const [pattern, part] of PATTERNS) {
    if (pattern.every((p, i) => w[i] === p) || w[0] === pattern.join('')) return part;
  }
  return null;
}

/** How a mesh's groups map to the boat's parts. */
export interface BoatParts {
  /** Per entry of `mesh.groups`: the part it is, or null (drawn with the hull, plainly). */
  readonly ofGroup: readonly (Part | null)[];
  /** The parts no group was recognised as, in {@link PARTS} order. */
  readonly missing: readonly Part[];
  /**
   * Indices into `mesh.groups` of the hull, the surface a stand-in clip plane is made from and
   * the water's footprint is measured on (a motor reaching deeper is no hull): the outer hull, or failing it the inner hull, or failing both the group (by name) whose box is
   * largest, which in a model of one group is the whole model.
   */
  readonly hullGroups: readonly number[];
  /** The box around the hull groups: where the water feels the boat. */
  readonly hullBounds: ObjBounds;
  /** The box around all groups recognised as `part`, or null when there are none. */
  bounds(part: Part): ObjBounds | null;
}

/** Matches each of the mesh's groups to a part. */
export function findParts(mesh: ObjMesh): BoatParts {
  // Once per name: a model can have a range per face, under a handful of names.
  const known = new Map<string, Part | null>();
  const ofGroup = mesh.groups.map((g) => {
    let part = known.get(g.name);
    if (part === undefined) known.set(g.name, (part = partOf(g.name)));
    return part;
  });
  const found = new Set(known.values());
  const missing = PARTS.filter((p) => !found.has(p));
  const bounds = (part: Part): ObjBounds | null => {
    let out: ObjBounds | null = null;
    const seen = new Set<string>();
    mesh.groups.forEach((g, i) => {
      if (ofGroup[i] !== part || seen.has(g.name)) return;
      seen.add(g.name);
      const b = mesh.groupBounds(g.name)!;
      if (out === null) out = b;
      else for (let k = 0; k < 3; k++) {
        out.min[k] = Math.min(out.min[k], b.min[k]);
        out.max[k] = Math.max(out.max[k], b.max[k]);
      }
    });
    return out;
  };
  const indicesOf = (part: Part): number[] => ofGroup.flatMap((p, i) => (p === part ? [i] : []));
  let hullGroups = indicesOf(PART.outerHull);
  if (hullGroups.length === 0) hullGroups = indicesOf(PART.innerHull);
  if (hullGroups.length === 0) {
    // By box volume, then plan area: a rub rail can stand wider than the hull, never as deep.
    let best = '';
    let bestVolume = -1;
    let bestArea = -1;
    for (const name of known.keys()) {
      const b = mesh.groupBounds(name)!;
      const area = (b.max[0] - b.min[0]) * (b.max[2] - b.min[2]);
      const volume = area * (b.max[1] - b.min[1]);
      if (volume > bestVolume || (volume === bestVolume && area > bestArea)) {
        best = name;
        bestVolume = volume;
        bestArea = area;
      }
    }
    hullGroups = mesh.groups.flatMap((g, i) => (g.name === best ? [i] : []));
  }
  const hullBounds: ObjBounds = { min: [Infinity, Infinity, Infinity], max: [-Infinity, -Infinity, -Infinity] };
  for (const name of new Set(hullGroups.map((i) => mesh.groups[i].name))) {
    const b = mesh.groupBounds(name)!;
    for (let k = 0; k < 3; k++) {
      hullBounds.min[k] = Math.min(hullBounds.min[k], b.min[k]);
      hullBounds.max[k] = Math.max(hullBounds.max[k], b.max[k]);
    }
  }
  return { ofGroup, missing, hullGroups, hullBounds, bounds };
}

/**
 * A notice for a model that lacks some of the boat's parts, naming them, or null when it has
 * them all. `name` is the model's file name.
 */
export function missingPartsNotice(name: string, parts: BoatParts): string | null {
  const { missing } = parts;
  if (missing.length === 0) return null;
  const list = missing.join(', ');
  if (missing.length === PARTS.length) {
    return (
      `The model ${name} has none of the boat's parts (${list}), so it is drawn as one rigid ` +
      "hull, with a clip plane made from its outline. Name its groups (g or o) after the parts " +
      'to paint them and turn the motor.'
    );
  }
  const clip = missing.includes(PART.clipPlane) ? "; a clip plane was made from the hull's outline" : '';
  return `The model ${name} lacks the parts ${list} (no group is named so)${clip}.`;
}
