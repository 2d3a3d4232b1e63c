// One drawn vehicle, as the engine built it: n arms (the front arm red), tilted rotor discs with
// spinning props, a thrust bar per rotor (0.12 m per hover thrust), its trail, and a shadow on
// the ground (a disc that fades with height: the eye's height cue). Coordinates are W.
// The rotors' discs, props and thrust bars are one instanced mesh each (one draw call for all
// rotors, not one per rotor): with software WebGL every draw call costs frame time, and compare
// mode draws several vehicles.
import * as THREE from "three";
import type { ModelInfo, State } from "./protocol";

/** The trail: a point every TRAIL_DT_S of flight time (its last point follows the vehicle), the
 * last TRAIL_POINTS of them (60 s). Per drawn frame it was one point: slow frames made a coarser
 * trail, fast ones a shorter one, and every point is a line primitive the GPU draws each frame. */
const TRAIL_POINTS = 1200, TRAIL_DT_S = 0.05;

export class VehicleDrawing {
  readonly group = new THREE.Group();
  readonly arms: THREE.Mesh[] = [];
  readonly shadow: THREE.Mesh;
  readonly trail: THREE.Line;
  /** Largest hub distance + rotor radius, m (sizes the shadow and the set-point marker). */
  readonly span_m: number;
  trailCount = 0;
  /** Rotor k's frame in the body frame: at its hub, +y along its thrust axis. */
  private rotorB: THREE.Matrix4[] = [];
  private spin: number[] = [];
  private discs: THREE.InstancedMesh;
  private props: THREE.InstancedMesh;
  private thrustBars: THREE.InstancedMesh;
  private m = new THREE.Matrix4();
  private local = new THREE.Matrix4();
  private trailPos = new Float32Array(TRAIL_POINTS * 3);
  private propAngle = 0;
  private trailT_s = -Infinity;

  constructor(readonly model: ModelInfo, colour: number | null = null, opacity = 1) {
    const fade = (m: THREE.Material) => { if (opacity < 1) { m.transparent = true; m.opacity *= opacity; m.depthWrite = false; } return m; };
    const [bx, by, bz] = model.body_size_m;
    this.group.add(new THREE.Mesh(new THREE.BoxGeometry(bx, by, bz), fade(new THREE.MeshStandardMaterial({ color: colour ?? 0x333a40 }))));
    const up = new THREE.Vector3(0, 1, 0);
    const hubs = model.rotor_position_B_m.map((p) => Math.hypot(p[0], p[1]));
    const radius = Math.max(0.04, 0.45 * Math.min(...hubs) * Math.sin(Math.PI / Math.max(3, model.rotors)) * 1.6);
    this.span_m = Math.max(...hubs) + radius;
    model.rotor_position_B_m.forEach((p, k) => {
      const len = Math.hypot(p[0], p[1]);
      const arm = new THREE.Mesh(new THREE.CylinderGeometry(0.008, 0.008, len, 8),
        fade(new THREE.MeshStandardMaterial({ color: k === 0 ? 0xd62728 : colour ?? 0x9aa4ad })));
      arm.position.set(p[0] / 2, p[1] / 2, p[2] / 2);
      arm.quaternion.setFromUnitVectors(up, new THREE.Vector3(p[0], p[1], 0).normalize());
      arm.name = `arm${k + 1}`;
      this.group.add(arm);
      this.arms.push(arm);
      const q = new THREE.Quaternion().setFromUnitVectors(up, new THREE.Vector3(...model.rotor_axis_B[k]).normalize()); // +y = thrust axis
      this.rotorB.push(new THREE.Matrix4().compose(new THREE.Vector3(...p), q, new THREE.Vector3(1, 1, 1)));
      this.spin.push(model.rotor_spin[k]);
    });
    const n = model.rotor_position_B_m.length;
    this.discs = new THREE.InstancedMesh(new THREE.CylinderGeometry(radius, radius, 0.002, 24),
      fade(new THREE.MeshBasicMaterial({ color: 0xffffff, transparent: true, opacity: 0.35 })), n);
    this.discs.name = "rotor-discs";
    this.props = new THREE.InstancedMesh(new THREE.BoxGeometry(2 * radius, 0.004, 0.012), fade(new THREE.MeshStandardMaterial({ color: 0x222222 })), n);
    this.props.name = "props";
    this.thrustBars = new THREE.InstancedMesh(new THREE.CylinderGeometry(0.006, 0.006, 1, 6), fade(new THREE.MeshBasicMaterial({ color: 0x9467bd })), n);
    this.thrustBars.name = "thrust-bar";
    const spinColour = [new THREE.Color(0x6baed6), new THREE.Color(0xfdae6b)];
    this.rotorB.forEach((r, k) => {
      this.discs.setMatrixAt(k, r);
      this.discs.setColorAt(k, spinColour[this.spin[k] > 0 ? 0 : 1]);
    });
    for (const im of [this.discs, this.props, this.thrustBars]) {
      im.frustumCulled = false; // the instances' bounds are not the geometry's
      this.group.add(im);
    }
    this.setRotors(new Array(n).fill(model.hover_thrust_per_rotor_n), new Array(n).fill(0));
    this.shadow = new THREE.Mesh(new THREE.CircleGeometry(1, 32),
      new THREE.MeshBasicMaterial({ color: 0x000000, transparent: true, opacity: 0.35, depthWrite: false }));
    this.shadow.name = "shadow";
    const tg = new THREE.BufferGeometry();
    tg.setAttribute("position", new THREE.BufferAttribute(this.trailPos, 3));
    tg.setDrawRange(0, 0);
    this.trail = new THREE.Line(tg, new THREE.LineBasicMaterial({ color: colour ?? 0xff7f0e }));
    this.trail.frustumCulled = false;
  }

  addTo(parent: THREE.Object3D): void { parent.add(this.group, this.shadow, this.trail); }
  removeFrom(parent: THREE.Object3D): void { parent.remove(this.group, this.shadow, this.trail); }

  /** Draw `s`, shifted by `offset` (compare mode draws designs side by side). */
  update(s: State, dtFrame: number, offset: [number, number, number] = [0, 0, 0]): void {
    const [w, x, y, z] = s.q_WB_wxyz;
    const p: [number, number, number] = [s.p_W[0] + offset[0], s.p_W[1] + offset[1], s.p_W[2] + offset[2]];
    this.group.position.set(...p);
    this.group.quaternion.set(x, y, z, w);
    this.propAngle += dtFrame * 25;
    this.setRotors(s.rotor_thrust_n, s.rotor_speed_rad_s);
    const h = Math.max(0, p[2]);
    this.shadow.position.set(p[0], p[1], 0.02);
    this.shadow.scale.setScalar(this.span_m * (1 + h / 40));
    (this.shadow.material as THREE.MeshBasicMaterial).opacity = 0.45 / (1 + h / 8);
    if (this.trailCount && s.t_s >= this.trailT_s && s.t_s - this.trailT_s < TRAIL_DT_S) {
      this.trailPos.set(p, 3 * (this.trailCount - 1)); // the last point follows the vehicle
    } else if (this.trailCount < TRAIL_POINTS) {
      this.trailPos.set(p, 3 * this.trailCount++);
      this.trailT_s = s.t_s;
    } else {
      this.trailPos.copyWithin(0, 3);
      this.trailPos.set(p, 3 * (TRAIL_POINTS - 1));
      this.trailT_s = s.t_s;
    }
    const g = this.trail.geometry;
    g.setDrawRange(0, this.trailCount);
    (g.attributes.position as THREE.BufferAttribute).needsUpdate = true;
  }

  clearTrail(): void { this.trailCount = 0; this.trailT_s = -Infinity; }

  /** Each rotor's thrust bar (0.12 m per hover thrust) and prop angle. */
  private setRotors(thrust_n: number[], speed_rad_s: number[]): void {
    const hover = this.model.hover_thrust_per_rotor_n || 1, m = this.m, local = this.local;
    thrust_n.forEach((t, k) => {
      const r = this.rotorB[k];
      if (!r) return;
      const len = Math.max(0.001, (0.12 * t) / hover);
      this.thrustBars.setMatrixAt(k, m.multiplyMatrices(r, local.makeScale(1, len, 1).setPosition(0, len / 2, 0)));
      const rel = speed_rad_s[k] > 0 ? speed_rad_s[k] / 400 : Math.sqrt(Math.max(0, t / hover));
      this.props.setMatrixAt(k, m.multiplyMatrices(r, local.makeRotationY(this.spin[k] * this.propAngle * rel).setPosition(0, 0.006, 0)));
    });
    this.thrustBars.instanceMatrix.needsUpdate = true;
    this.props.instanceMatrix.needsUpdate = true;
    this.thrustBars.boundingSphere = null; // recomputed when a ray needs it (ownVehicleCover)
    this.props.boundingSphere = null;
  }
}
