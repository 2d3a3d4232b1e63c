// The wind made visible: streaks in a box around the vehicle, each moved every frame by the air
// velocity that acts at the vehicle (gusts included) and drawn as a short line along it, so the
// eye sees its direction, speed and changes. Streaks that leave the box re-enter on the far side.
import * as THREE from "three";

const COUNT = 300;
const HALF_M = [8, 8, 4]; // box half-sizes around the vehicle, m (x, y, z)
const STREAK_S = 0.25; // a streak's length is the distance the air moves in this time

export class WindField {
  readonly lines: THREE.LineSegments;
  private pos = new Float32Array(COUNT * 6);
  private rel = new Float32Array(COUNT * 3); // positions relative to the box centre, m
  enabled = true;

  constructor() {
    for (let i = 0; i < COUNT; i++) for (let a = 0; a < 3; a++) this.rel[3 * i + a] = (Math.random() * 2 - 1) * HALF_M[a];
    const g = new THREE.BufferGeometry();
    g.setAttribute("position", new THREE.BufferAttribute(this.pos, 3));
    this.lines = new THREE.LineSegments(g, new THREE.LineBasicMaterial({ color: 0x2b5fa0 }));
    this.lines.frustumCulled = false;
    this.lines.name = "wind-streaks";
  }

  /** Move the streaks by `air_W_mps` for `dt` seconds around `centre` (W). */
  update(centre: [number, number, number], air_W_mps: [number, number, number], dt: number): void {
    const speed = Math.hypot(...air_W_mps);
    this.lines.visible = this.enabled && speed > 0.02;
    if (!this.lines.visible) return;
    for (let i = 0; i < COUNT; i++) {
      for (let a = 0; a < 3; a++) {
        let r = this.rel[3 * i + a] + air_W_mps[a] * dt;
        const h = HALF_M[a];
        if (r > h) r -= 2 * h; else if (r < -h) r += 2 * h;
        this.rel[3 * i + a] = r;
        const head = centre[a] + r;
        this.pos[6 * i + a] = head - air_W_mps[a] * STREAK_S;
        this.pos[6 * i + 3 + a] = head;
      }
      this.pos[6 * i + 2] = Math.max(0.02, this.pos[6 * i + 2]);
      this.pos[6 * i + 5] = Math.max(0.02, this.pos[6 * i + 5]);
    }
    (this.lines.geometry.attributes.position as THREE.BufferAttribute).needsUpdate = true;
  }

  /** Mean displacement of the streak heads since `before` (tests: the streaks follow the air). */
  snapshot(): Float32Array { return this.rel.slice(); }
}
