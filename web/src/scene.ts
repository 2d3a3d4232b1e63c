// The 3D view. Every object lives under `world`, the one root transform that turns the
// simulation's z-up world frame W into three.js's y-up frame; inside it, coordinates are W.
import * as THREE from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";
import type { ModelInfo, State } from "./protocol";

export type CameraMode = "orbit" | "pursuit" | "onboard";
const TRAIL_POINTS = 2000;

export class View {
  readonly renderer: THREE.WebGLRenderer;
  readonly scene = new THREE.Scene();
  readonly world = new THREE.Group();
  readonly camera = new THREE.PerspectiveCamera(55, 1, 0.02, 2000);
  readonly controls: OrbitControls;
  cameraMode: CameraMode = "pursuit";
  vehicle = new THREE.Group();
  arms: THREE.Mesh[] = [];
  private props: { mesh: THREE.Object3D; spin: number }[] = [];
  private thrustBars: THREE.Mesh[] = [];
  private model: ModelInfo | null = null;
  private wind: THREE.ArrowHelper;
  private setpoint: THREE.Mesh;
  private trail: THREE.Line;
  private trailPos = new Float32Array(TRAIL_POINTS * 3);
  private trailCount = 0;
  private propAngle = 0;
  /** t_s of the State last drawn (tests compare the drawn pose with the file at this time). */
  drawnT_s = NaN;

  constructor(host: HTMLElement) {
    // No MSAA: with software WebGL (headless, VMs) it costs more than the whole scene.
    this.renderer = new THREE.WebGLRenderer({ antialias: false, powerPreference: "high-performance" });
    this.renderer.setPixelRatio(1);
    host.appendChild(this.renderer.domElement);
    this.scene.background = new THREE.Color(0xdfe8f0);
    this.world.rotation.x = -Math.PI / 2; // W z-up → three y-up
    this.scene.add(this.world);
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x667788, 2.2));
    const sun = new THREE.DirectionalLight(0xffffff, 1.5);
    sun.position.set(10, 30, 10);
    this.scene.add(sun);

    // Ground grid in the W xy plane: 1 m cells inside a 10 m grid, 200 m across.
    for (const [size, div, c1, c2] of [[200, 200, 0xb8c4cc, 0xc8d2d8], [200, 20, 0x7f8c96, 0x7f8c96]] as const) {
      const g = new THREE.GridHelper(size, div, c1, c2);
      g.rotation.x = Math.PI / 2; // GridHelper lies in its xz plane; W ground is xy
      g.position.z = size === 200 && div === 20 ? 0.002 : 0;
      this.world.add(g);
    }
    const axes = new THREE.AxesHelper(2); // x red, y green, z blue (W)
    this.world.add(axes);

    this.wind = new THREE.ArrowHelper(new THREE.Vector3(1, 0, 0), new THREE.Vector3(), 1, 0x1f77b4, 0.3, 0.15);
    this.world.add(this.wind);
    this.setpoint = new THREE.Mesh(new THREE.SphereGeometry(0.12, 16, 12),
      new THREE.MeshBasicMaterial({ color: 0x2ca02c, wireframe: true }));
    this.world.add(this.setpoint);
    const tg = new THREE.BufferGeometry();
    tg.setAttribute("position", new THREE.BufferAttribute(this.trailPos, 3));
    tg.setDrawRange(0, 0);
    this.trail = new THREE.Line(tg, new THREE.LineBasicMaterial({ color: 0xff7f0e }));
    this.trail.frustumCulled = false;
    this.world.add(this.trail);
    this.world.add(this.vehicle);

    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.enabled = false;
    this.camera.position.set(3, 16, 3);
    this.resize();
    window.addEventListener("resize", () => this.resize());
  }

  resize(): void {
    const w = window.innerWidth, h = window.innerHeight;
    this.renderer.setSize(w, h);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
  }

  /** Rebuild the vehicle from the engine's model (n arms, tilted rotor axes, front arm red). */
  build(model: ModelInfo): void {
    this.model = model;
    this.world.remove(this.vehicle);
    this.vehicle = new THREE.Group();
    this.arms = [];
    this.props = [];
    this.thrustBars = [];
    const [bx, by, bz] = model.body_size_m;
    const body = new THREE.Mesh(new THREE.BoxGeometry(bx, by, bz), new THREE.MeshStandardMaterial({ color: 0x333a40 }));
    this.vehicle.add(body);
    const up = new THREE.Vector3(0, 1, 0);
    const radius = Math.max(0.04, 0.45 * Math.min(...model.rotor_position_B_m.map((p) => Math.hypot(p[0], p[1]))) *
      Math.sin(Math.PI / Math.max(3, model.rotors)) * 1.6);
    model.rotor_position_B_m.forEach((p, k) => {
      const hub = new THREE.Vector3(...p);
      const len = Math.hypot(p[0], p[1]);
      const arm = new THREE.Mesh(new THREE.CylinderGeometry(0.008, 0.008, len, 8),
        new THREE.MeshStandardMaterial({ color: k === 0 ? 0xd62728 : 0x9aa4ad }));
      arm.position.set(p[0] / 2, p[1] / 2, p[2] / 2);
      arm.quaternion.setFromUnitVectors(up, new THREE.Vector3(p[0], p[1], 0).normalize());
      arm.name = `arm${k + 1}`;
      this.vehicle.add(arm);
      this.arms.push(arm);
      const axis = new THREE.Vector3(...model.rotor_axis_B[k]).normalize();
      const rotor = new THREE.Group();
      rotor.position.copy(hub);
      rotor.quaternion.setFromUnitVectors(up, axis); // rotor group's +y = thrust axis
      const disc = new THREE.Mesh(new THREE.CylinderGeometry(radius, radius, 0.002, 24),
        new THREE.MeshBasicMaterial({ color: model.rotor_spin[k] > 0 ? 0x6baed6 : 0xfdae6b, transparent: true, opacity: 0.35 }));
      rotor.add(disc);
      const prop = new THREE.Mesh(new THREE.BoxGeometry(2 * radius, 0.004, 0.012),
        new THREE.MeshStandardMaterial({ color: 0x222222 }));
      prop.position.y = 0.006;
      rotor.add(prop);
      const bar = new THREE.Mesh(new THREE.CylinderGeometry(0.006, 0.006, 1, 6), new THREE.MeshBasicMaterial({ color: 0x9467bd }));
      rotor.add(bar);
      this.props.push({ mesh: prop, spin: model.rotor_spin[k] });
      this.thrustBars.push(bar);
      this.vehicle.add(rotor);
    });
    this.world.add(this.vehicle);
    this.trailCount = 0;
  }

  update(s: State, setpoint: [number, number, number], dtFrame: number): void {
    const [w, x, y, z] = s.q_WB_wxyz;
    this.drawnT_s = s.t_s;
    this.vehicle.position.set(...s.p_W);
    this.vehicle.quaternion.set(x, y, z, w);
    const hover = this.model?.hover_thrust_per_rotor_n || 1;
    this.propAngle += dtFrame * 25;
    s.rotor_thrust_n.forEach((t, k) => {
      const bar = this.thrustBars[k];
      if (!bar) return;
      const len = Math.max(0.001, 0.12 * t / hover); // 0.12 m per hover thrust
      bar.scale.y = len;
      bar.position.y = len / 2;
      const p = this.props[k];
      const rel = s.rotor_speed_rad_s[k] > 0 ? s.rotor_speed_rad_s[k] / 400 : Math.sqrt(Math.max(0, t / hover));
      p.mesh.rotation.y = p.spin * this.propAngle * rel;
    });
    const wv = new THREE.Vector3(...s.wind_v_W);
    const speed = wv.length();
    this.wind.visible = speed > 0.01;
    if (speed > 0.01) {
      this.wind.position.set(s.p_W[0], s.p_W[1], s.p_W[2] + 0.6);
      this.wind.setDirection(wv.clone().normalize());
      this.wind.setLength(0.3 + 0.2 * speed, 0.15, 0.08);
    }
    this.setpoint.position.set(...setpoint);
    this.setpoint.visible = !s.replay; // a replay has no set-point to show
    if (this.trailCount < TRAIL_POINTS) {
      this.trailPos.set(s.p_W, 3 * this.trailCount++);
    } else {
      this.trailPos.copyWithin(0, 3);
      this.trailPos.set(s.p_W, 3 * (TRAIL_POINTS - 1));
    }
    const g = this.trail.geometry;
    g.setDrawRange(0, this.trailCount);
    (g.attributes.position as THREE.BufferAttribute).needsUpdate = true;
  }

  clearTrail(): void { this.trailCount = 0; }

  render(): void {
    this.world.updateMatrixWorld();
    const pos = this.vehicle.getWorldPosition(new THREE.Vector3());
    this.controls.enabled = this.cameraMode === "orbit";
    if (this.cameraMode === "orbit") {
      this.controls.target.copy(pos);
      this.controls.update();
    } else {
      // Body x (forward) and z (up) in three coordinates.
      const m = this.vehicle.matrixWorld;
      const fwd = new THREE.Vector3(1, 0, 0).transformDirection(m);
      const flat = new THREE.Vector3(fwd.x, 0, fwd.z);
      if (flat.lengthSq() < 1e-6) flat.set(1, 0, 0);
      flat.normalize();
      if (this.cameraMode === "pursuit") {
        this.camera.position.copy(pos).addScaledVector(flat, -1.6).add(new THREE.Vector3(0, 0.6, 0));
        this.camera.up.set(0, 1, 0);
        this.camera.lookAt(pos);
      } else {
        const upB = new THREE.Vector3(0, 0, 1).transformDirection(m);
        this.camera.position.copy(pos).addScaledVector(upB, 0.06).addScaledVector(fwd, 0.06);
        this.camera.up.copy(upB);
        this.camera.lookAt(this.camera.position.clone().add(fwd));
      }
    }
    this.renderer.render(this.scene, this.camera);
  }
}

/** Roll, pitch, yaw (Z-Y-X intrinsic) in degrees from a body → world quaternion (w, x, y, z). */
export function eulerDeg(q: [number, number, number, number]): [number, number, number] {
  const [w, x, y, z] = q;
  const roll = Math.atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y));
  const pitch = Math.asin(Math.max(-1, Math.min(1, 2 * (w * y - z * x))));
  const yaw = Math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z));
  const d = 180 / Math.PI;
  return [roll * d, pitch * d, yaw * d];
}
