/**
 * The boat's group names, in the order the file has them: the contract between
 * public/models/boat.obj and the renderer (src/model/parts.ts spells the same names for the app).
 */
export const PART = {
  outerHull: 'outer_hull',
  innerHull: 'inner_hull',
  trim: 'trim',
  motor: 'motor',
  tiller: 'tiller',
  propeller: 'propeller',
  clipPlane: 'clip_plane',
};

/** Every group name, in file order. */
export const PARTS = Object.values(PART);
