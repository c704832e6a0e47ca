/** The default boat's OBJ rewritten as other exporters would, for the model tests (unit and browser). */

/** boat.obj as Blender writes it: each group an `o` with Blender's suffixes and a material. */
export function blenderStyle(text: string): string {
  const names: Record<string, [string, string]> = {
    outer_hull: ['Outer_Hull.001', 'Paint'],
    inner_hull: ['InnerHull.003', 'Varnish'],
    trim: ['Trim_Cube.002', 'Varnish'],
    motor: ['Motor.001', 'Metal'],
    tiller: ['Tiller_Cylinder.004', 'Metal'],
    propeller: ['Propeller.001', 'Metal'],
    clip_plane: ['Clip_Plane.001', 'Metal'],
  };
  let material: string | null = null;
  const out: string[] = [];
  for (const line of text.split('\n')) {
    if (line.startsWith('g ')) {
      const [name, m] = names[line.slice(2).trim()];
      out.push(`o ${name}`);
      material = m;
    } else {
      if (line.startsWith('f ') && material !== null) {
        out.push(`s 0`, `usemtl ${material}`);
        material = null;
      }
      out.push(line);
    }
  }
  return out.join('\n');
}

/** boat.obj with no part names and no clip plane. */
export function noParts(text: string): string {
  let k = 0;
  let clip = false;
  const out: string[] = [];
  for (const line of text.split('\n')) {
    if (line.startsWith('g ')) {
      clip = line.includes('clip_plane');
      out.push(`g Object_${k++}`);
    } else if (!(clip && line.startsWith('f '))) out.push(line);
  }
  return out.join('\n');
}

/**
 * boat.obj moved by (dx, 0, dz): a model whose origin is elsewhere than its hull's centre (its
 * transom, its bow), as many exporters leave it. Each `v` keeps six decimals, as the file has.
 */
export function moved(text: string, dx: number, dz: number): string {
  return text
    .split('\n')
    .map((line) => {
      if (!line.startsWith('v ')) return line;
      const [x, y, z, ...rest] = line.slice(2).trim().split(/\s+/).map(Number);
      return ['v', (x! + dx).toFixed(6), y!.toFixed(6), (z! + dz).toFixed(6), ...rest].join(' ');
    })
    .join('\n');
}
