// The world the vehicle flies in, in W coordinates (z up, metres): the ground (the clear colour), a sky dome
// with a horizon, a two-level grid whose lines fade out with distance (no moiré far out), and
// 10 m poles banded every metre as scale and height references. Unlit materials, fades in vertex
// colours or computed per line pixel: with software WebGL every per-pixel operation costs frame
// rate, and so does every primitive and every draw call (a 1-cell-per-segment grid of 9,000 line
// segments cost more than the rest of the scene; a pole of 10 meshes was 10 draw calls).
import * as THREE from "three";

export const SKY_TOP = 0x5b8fd0, HORIZON = 0xdde8f0, GROUND = 0xa3b18f;

/** What the view calls before each render (the grids' lines cut at the camera). */
export interface Environment { beforeRender(camera: THREE.Camera, world: THREE.Object3D): void; }

export function addEnvironment(scene: THREE.Scene, world: THREE.Group): Environment {
  // The ground is the clear colour: below the sky dome's rim everything is ground, at no
  // per-pixel cost (a full-screen ground mesh halves the frame rate with software WebGL).
  scene.background = new THREE.Color(GROUND);
  world.add(skyDome());
  const grids = [new FadingGrid(1, 30, 0x7d8e6d, "grid-1m", 0.002), new FadingGrid(10, 400, 0x5f7051, "grid-10m", 0.004)];
  world.add(...grids.map((g) => g.lines));
  world.add(new THREE.AxesHelper(2)); // x red, y green, z blue (W)
  for (const [x, y] of [[10, 10], [10, -10], [-10, 10], [-10, -10]]) world.add(pole(x, y));
  const frustum = new THREE.Frustum(), clip = new THREE.Matrix4();
  return {
    beforeRender(camera, w) {
      // the view frustum's planes in W (the grids sit untransformed in `world`): clip = P V M p_W
      clip.multiplyMatrices(camera.projectionMatrix, camera.matrixWorldInverse).multiply(w.matrixWorld);
      frustum.setFromProjectionMatrix(clip);
      for (const g of grids) g.clipTo(frustum.planes);
    },
  };
}

/** Grid lines every `cell` m out to `radius` m, each one line primitive from rim to rim, whose
 * colour goes from `colour` at the origin to the ground colour at `radius` (the far lines vanish
 * smoothly): the fade is computed per line pixel from its distance to the origin. */
class FadingGrid {
  readonly lines: THREE.LineSegments;
  /** The whole lines (W, m): two points a line. */
  private full: Float32Array;
  private drawn: Float32Array;

  constructor(cell: number, radius: number, colour: number, name: string, z: number) {
    const n = Math.round(radius / cell);
    const pos: number[] = [];
    for (let i = -n; i <= n; i++) {
      const half = Math.sqrt(n * n - i * i) * cell; // where line i meets the rim
      if (half < cell) continue;
      pos.push(i * cell, -half, z, i * cell, half, z, -half, i * cell, z, half, i * cell, z);
    }
    this.full = new Float32Array(pos);
    this.drawn = this.full.slice();
    const g = new THREE.BufferGeometry();
    g.setAttribute("position", new THREE.BufferAttribute(this.drawn, 3));
    this.lines = new THREE.LineSegments(g, new THREE.ShaderMaterial({
      uniforms: { near: { value: new THREE.Color(colour) }, far: { value: new THREE.Color(GROUND) }, radius: { value: radius } },
      // position is in W: the fade of the distance to the origin
      vertexShader: "varying vec2 vW;\nvoid main() { vW = position.xy; gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0); }",
      fragmentShader: `uniform vec3 near; uniform vec3 far; uniform float radius; varying vec2 vW;
void main() {
  gl_FragColor = vec4(mix(near, far, min(1.0, pow(length(vW) / radius, 1.5))), 1.0);
  #include <colorspace_fragment>
}`,
    }));
    this.lines.frustumCulled = false;
    this.lines.name = name;
  }

  /** Draw only the part of each line inside the view frustum (`planes` in W, normals inward):
   * software WebGL (SwiftShader) drops a line that reaches behind the camera instead of clipping
   * it (the lines along the view direction vanished). */
  clipTo(planes: THREE.Plane[]): void {
    const f = this.full, d = this.drawn;
    let m = 0;
    for (let k = 0; k < f.length; k += 6) {
      // the part t0 … t1 of a → b inside every plane (Liang–Barsky)
      let t0 = 0, t1 = 1;
      for (const pl of planes) {
        const n = pl.normal;
        const da = n.x * f[k] + n.y * f[k + 1] + n.z * f[k + 2] + pl.constant;
        const db = n.x * f[k + 3] + n.y * f[k + 4] + n.z * f[k + 5] + pl.constant;
        if (da < 0 && db < 0) { t0 = 1; t1 = 0; break; }
        if (da < 0) t0 = Math.max(t0, da / (da - db));
        else if (db < 0) t1 = Math.min(t1, da / (da - db));
      }
      if (t1 <= t0) continue;
      for (let a = 0; a < 3; a++) {
        const p = f[k + a], q = f[k + 3 + a];
        d[m + a] = p + (q - p) * t0;
        d[m + 3 + a] = p + (q - p) * t1;
      }
      m += 6;
    }
    const g = this.lines.geometry;
    g.setDrawRange(0, m / 3);
    (g.attributes.position as THREE.BufferAttribute).needsUpdate = true;
  }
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

/** A 10 m pole in 1 m bands (red/white), standing on the ground at (x, y): one mesh, each
 * triangle coloured by the band its centre is in. */
function pole(x: number, y: number): THREE.Mesh {
  const bands = [0xc0392b, 0xf4f4f4].map((c) => new THREE.Color(c));
  const geo = new THREE.CylinderGeometry(0.05, 0.05, 10, 6, 10).toNonIndexed();
  geo.rotateX(Math.PI / 2); // cylinder axis y → W z
  geo.translate(x, y, 5);
  const pos = geo.attributes.position as THREE.BufferAttribute;
  const colours = new Float32Array(pos.count * 3);
  for (let t = 0; t < pos.count; t += 3) {
    const zc = (pos.getZ(t) + pos.getZ(t + 1) + pos.getZ(t + 2)) / 3;
    const c = bands[Math.min(9, Math.max(0, Math.floor(zc))) % 2];
    for (let v = t; v < t + 3; v++) colours.set([c.r, c.g, c.b], 3 * v);
  }
  geo.setAttribute("color", new THREE.BufferAttribute(colours, 3));
  const mesh = new THREE.Mesh(geo, new THREE.MeshBasicMaterial({ vertexColors: true }));
  mesh.name = "pole";
  return mesh;
}
