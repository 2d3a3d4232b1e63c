// The world the vehicle flies in, in W coordinates (z up, metres): the ground (the clear colour), a sky dome
// with a horizon, a two-level grid whose lines fade out with distance (no moiré far out), and
// 10 m poles banded every metre as scale and height references. Unlit materials and fades baked
// into vertex colours: with software WebGL every per-pixel operation costs frame rate.
import * as THREE from "three";

export const SKY_TOP = 0x5b8fd0, HORIZON = 0xdde8f0, GROUND = 0xa3b18f;

export function addEnvironment(scene: THREE.Scene, world: THREE.Group): void {
  // The ground is the clear colour: below the sky dome's rim everything is ground, at no
  // per-pixel cost (a full-screen ground mesh halves the frame rate with software WebGL).
  scene.background = new THREE.Color(GROUND);
  world.add(skyDome());
  world.add(fadingGrid(1, 30, 0x7d8e6d, "grid-1m", 0.002), fadingGrid(10, 400, 0x5f7051, "grid-10m", 0.004));
  world.add(new THREE.AxesHelper(2)); // x red, y green, z blue (W)
  for (const [x, y] of [[10, 10], [10, -10], [-10, 10], [-10, -10]]) world.add(pole(x, y));
}

/** Grid lines every `cell` m out to `radius` m, in 1-cell segments whose colour goes from
 * `colour` at the origin to the ground colour at `radius` (the far lines vanish smoothly). */
function fadingGrid(cell: number, radius: number, colour: number, name: string, z: number): THREE.LineSegments {
  const n = Math.round(radius / cell);
  const pos: number[] = [], col: number[] = [];
  const near = new THREE.Color(colour), far = new THREE.Color(GROUND);
  const c = (x: number, y: number) => near.clone().lerp(far, Math.min(1, Math.pow(Math.hypot(x, y) / radius, 1.5)));
  for (let i = -n; i <= n; i++) {
    for (let j = -n; j < n; j++) {
      for (const [x0, y0, x1, y1] of [[i * cell, j * cell, i * cell, (j + 1) * cell], [j * cell, i * cell, (j + 1) * cell, i * cell]]) {
        if (Math.hypot(x0, y0) > radius && Math.hypot(x1, y1) > radius) continue;
        pos.push(x0, y0, z, x1, y1, z);
        const a = c(x0, y0), b = c(x1, y1);
        col.push(a.r, a.g, a.b, b.r, b.g, b.b);
      }
    }
  }
  const g = new THREE.BufferGeometry();
  g.setAttribute("position", new THREE.Float32BufferAttribute(pos, 3));
  g.setAttribute("color", new THREE.Float32BufferAttribute(col, 3));
  const lines = new THREE.LineSegments(g, new THREE.LineBasicMaterial({ vertexColors: true }));
  lines.name = name;
  return lines;
}

/** A hemisphere coloured from the horizon (its rim) to the zenith, drawn behind everything. */
function skyDome(): THREE.Mesh {
  const geo = new THREE.SphereGeometry(1500, 16, 8, 0, Math.PI * 2, 0, Math.PI / 2);
  const top = new THREE.Color(SKY_TOP), rim = new THREE.Color(HORIZON);
  const pos = geo.attributes.position as THREE.BufferAttribute;
  const colours = new Float32Array(pos.count * 3);
  for (let i = 0; i < pos.count; i++) {
    const c = rim.clone().lerp(top, Math.pow(Math.max(0, pos.getY(i) / 1500), 0.6));
    colours.set([c.r, c.g, c.b], 3 * i);
  }
  geo.setAttribute("color", new THREE.BufferAttribute(colours, 3));
  const sky = new THREE.Mesh(geo, new THREE.MeshBasicMaterial({ vertexColors: true, side: THREE.BackSide, depthWrite: false }));
  sky.rotation.x = Math.PI / 2; // the sphere's +y pole → W +z
  sky.renderOrder = -1;
  sky.name = "sky";
  return sky;
}

/** A 10 m pole in 1 m bands (red/white), standing on the ground at (x, y). */
function pole(x: number, y: number): THREE.Group {
  const g = new THREE.Group();
  g.name = "pole";
  const geo = new THREE.CylinderGeometry(0.05, 0.05, 1, 6);
  const mats = [new THREE.MeshBasicMaterial({ color: 0xc0392b }), new THREE.MeshBasicMaterial({ color: 0xf4f4f4 })];
  for (let k = 0; k < 10; k++) {
    const band = new THREE.Mesh(geo, mats[k % 2]);
    band.rotation.x = Math.PI / 2; // cylinder axis y → W z
    band.position.set(x, y, k + 0.5);
    g.add(band);
  }
  return g;
}
