// The 3D view. Every object lives under `world`, the one root transform that turns the
// simulation's z-up world frame W into three.js's y-up frame; inside it, coordinates are W.
import * as THREE from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";
import { addEnvironment, type Environment } from "./environment";
import type { ModelInfo, State } from "./protocol";
import { VehicleDrawing } from "./vehicle3d";
import { WindField } from "./windfield";

export type CameraMode = "orbit" | "pursuit" | "onboard";
/** Compare mode: designs drawn side by side (this far apart in y) or as ghosts on one set-point. */
export const SIDE_BY_SIDE_M = 2.0;
/** Software WebGL (SwiftShader, llvmpipe) pays per pixel, and so do the read-back and compositing
 * of each frame: the view is drawn at the first of these fractions of the screen's resolution,
 * the next one while frames run below ADAPT_LOW_FPS, the previous one again above ADAPT_HIGH_FPS
 * (judged every ADAPT_S). */
export const SOFTWARE_PIXEL_RATIOS = [0.75, 0.625, 0.5];
const ADAPT_LOW_FPS = 28, ADAPT_HIGH_FPS = 45, ADAPT_S = 2;

export class View {
  readonly renderer: THREE.WebGLRenderer;
  readonly scene = new THREE.Scene();
  readonly world = new THREE.Group();
  readonly camera = new THREE.PerspectiveCamera(55, 1, 0.02, 3000);
  readonly controls: OrbitControls;
  readonly windField = new WindField();
  cameraMode: CameraMode = "pursuit";
  /** The drawn vehicles: one, or one per design in compare mode (the first is the camera's). */
  drawings: VehicleDrawing[] = [];
  ghosts = false;
  private environment: Environment;
  private windArrow: THREE.ArrowHelper;
  private setpoint: THREE.Group;
  private setpointBall: THREE.Mesh;
  private setpointLine: THREE.Line;
  /** t_s of the State last drawn (tests compare the drawn pose with the file at this time). */
  drawnT_s = NaN;
  /** The State last drawn (first vehicle): tests compare what the frame showed with what it drew from. */
  drawnState: State | null = null;
  /** True when WebGL runs in software (the view is drawn at reduced resolution). */
  readonly software: boolean;
  /** The fraction of the screen's resolution the view is drawn at. */
  pixelRatio: number;
  private ratioStep = 0;
  private adaptT = NaN;
  private adaptFrames = 0;
  /** The air velocity the streaks moved with in the last frame, W m/s. */
  streakAir_W_mps: [number, number, number] = [0, 0, 0];

  constructor(host: HTMLElement) {
    // No MSAA: with software WebGL (headless, VMs) it costs more than the whole scene.
    this.renderer = new THREE.WebGLRenderer({ antialias: false, powerPreference: "high-performance" });
    this.software = isSoftwareGl(this.renderer);
    this.pixelRatio = this.software ? SOFTWARE_PIXEL_RATIOS[0] : 1;
    this.renderer.setPixelRatio(this.pixelRatio);
    host.appendChild(this.renderer.domElement);
    this.world.rotation.x = -Math.PI / 2; // W z-up → three y-up
    this.scene.add(this.world);
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x667788, 2.2));
    const sun = new THREE.DirectionalLight(0xffffff, 1.5);
    sun.position.set(10, 30, 10);
    this.scene.add(sun);
    this.environment = addEnvironment(this.scene, this.world);

    this.windArrow = new THREE.ArrowHelper(new THREE.Vector3(1, 0, 0), new THREE.Vector3(), 1, 0x1f4e9b, 0.3, 0.15);
    this.windArrow.name = "wind-arrow";
    this.world.add(this.windArrow, this.windField.lines);
    this.setpoint = new THREE.Group();
    this.setpointBall = new THREE.Mesh(new THREE.SphereGeometry(1, 16, 12), new THREE.MeshBasicMaterial({ color: 0x2ca02c, wireframe: true }));
    const lg = new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(0, 0, 0), new THREE.Vector3(0, 0, -1)]);
    this.setpointLine = new THREE.Line(lg, new THREE.LineDashedMaterial({ color: 0x2ca02c, dashSize: 0.5, gapSize: 0.3 }));
    this.setpoint.add(this.setpointBall, this.setpointLine);
    this.setpoint.name = "setpoint";
    this.world.add(this.setpoint);

    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.enabled = false;
    this.camera.position.set(3, 16, 3);
    this.resize();
    window.addEventListener("resize", () => this.resize());
  }

  /** The first (camera's) vehicle; its arms and group (tests read them). */
  get vehicle(): THREE.Group { return this.drawings[0]?.group ?? new THREE.Group(); }
  get arms(): THREE.Mesh[] { return this.drawings[0]?.arms ?? []; }
  get trailCount(): number { return this.drawings[0]?.trailCount ?? 0; }

  resize(): void {
    const w = window.innerWidth, h = window.innerHeight;
    this.renderer.setSize(w, h);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
  }

  /** Rebuild the drawn vehicles from the engine's models (one per design, each in its colour). */
  build(models: ModelInfo[], colours: (number | null)[] = [null]): void {
    for (const d of this.drawings) d.removeFrom(this.world);
    this.drawings = models.map((m, i) => new VehicleDrawing(m, colours[i] ?? null, this.ghosts && i > 0 ? 0.45 : 1));
    for (const d of this.drawings) d.addTo(this.world);
    const r = Math.max(0.06, 0.3 * (this.drawings[0]?.span_m ?? 0.2));
    this.setpointBall.scale.setScalar(r);
  }

  /** Where design i is drawn relative to where it flies (side by side: spread in y). */
  offset(i: number): [number, number, number] {
    if (this.ghosts || this.drawings.length < 2) return [0, 0, 0];
    return [0, (i - (this.drawings.length - 1) / 2) * -SIDE_BY_SIDE_M, 0];
  }

  /** Draw the states (one per drawn vehicle); `air_W_mps` moves the streaks. */
  update(states: State[], setpoint: [number, number, number], air_W_mps: [number, number, number], dtFrame: number): void {
    const s = states[0];
    this.drawnT_s = s.t_s;
    this.drawnState = s;
    states.forEach((st, i) => this.drawings[i]?.update(st, dtFrame, this.offset(i)));
    const p = this.vehicle.position;
    const speed = Math.hypot(...air_W_mps);
    this.windArrow.visible = speed > 0.01;
    if (speed > 0.01) {
      this.windArrow.position.set(p.x, p.y, p.z + 0.6);
      this.windArrow.setDirection(new THREE.Vector3(...air_W_mps).normalize());
      this.windArrow.setLength(0.3 + 0.2 * speed, 0.15, 0.08);
    }
    this.streakAir_W_mps = air_W_mps;
    this.windField.update([p.x, p.y, p.z], air_W_mps, dtFrame);
    const o = this.offset(0);
    this.setpoint.position.set(setpoint[0] + o[0], setpoint[1] + o[1], setpoint[2]);
    this.setpointLine.scale.z = Math.max(0.01, setpoint[2]);
    this.setpointLine.computeLineDistances();
    this.setpoint.visible = !s.replay; // a replay has no set-point to show
  }

  clearTrail(): void { for (const d of this.drawings) d.clearTrail(); }

  render(): void {
    this.world.updateMatrixWorld();
    // The camera follows the first vehicle, or the middle of the row of compared designs.
    const pos = this.vehicle.getWorldPosition(new THREE.Vector3());
    let spread = 0;
    if (this.drawings.length > 1) {
      const ps = this.drawings.map((d) => d.group.getWorldPosition(new THREE.Vector3()));
      pos.set(0, 0, 0);
      for (const p of ps) pos.add(p);
      pos.divideScalar(ps.length);
      spread = Math.max(...ps.map((p) => p.distanceTo(pos)));
    }
    this.controls.enabled = this.cameraMode === "orbit";
    // On board, the pilot's own vehicle (its thrust bars, props) would block the view: hide it.
    if (this.drawings[0]) this.drawings[0].group.visible = this.cameraMode !== "onboard";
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
        const back = 1.6 + 4 * (this.drawings[0]?.span_m ?? 0.2) + 1.6 * spread;
        this.camera.position.copy(pos).addScaledVector(flat, -back).add(new THREE.Vector3(0, 0.4 * back, 0));
        this.camera.up.set(0, 1, 0);
        this.camera.lookAt(pos);
      } else {
        const upB = new THREE.Vector3(0, 0, 1).transformDirection(m);
        this.camera.position.copy(pos).addScaledVector(upB, 0.06).addScaledVector(fwd, 0.06);
        this.camera.up.copy(upB);
        this.camera.lookAt(this.camera.position.clone().add(fwd));
      }
    }
    this.camera.updateMatrixWorld();
    this.environment.beforeRender(this.camera, this.world);
    this.renderer.render(this.scene, this.camera);
    this.adaptResolution(performance.now());
  }

  /** Software WebGL: a step down the resolutions while the frame rate is low, up while it is high. */
  private adaptResolution(now: number): void {
    if (!this.software) return;
    if (!Number.isFinite(this.adaptT)) { this.adaptT = now; this.adaptFrames = 0; return; }
    this.adaptFrames++;
    if (now - this.adaptT < 1000 * ADAPT_S) return;
    const fps = (1000 * this.adaptFrames) / (now - this.adaptT);
    this.adaptT = now; this.adaptFrames = 0;
    const want = this.ratioStep + (fps < ADAPT_LOW_FPS ? 1 : fps > ADAPT_HIGH_FPS ? -1 : 0);
    const step = Math.max(0, Math.min(SOFTWARE_PIXEL_RATIOS.length - 1, want));
    if (step === this.ratioStep) return;
    this.ratioStep = step;
    this.pixelRatio = SOFTWARE_PIXEL_RATIOS[step];
    this.renderer.setPixelRatio(this.pixelRatio);
    this.resize();
  }

  /** Fraction of a 9 × 9 grid of camera rays that hit a drawn vehicle within 2 m (a blocked view). */
  ownVehicleCover(): number {
    const ray = new THREE.Raycaster(undefined, undefined, 0, 2);
    const targets = this.drawings.map((d) => d.group).filter((g) => g.visible);
    let hits = 0;
    for (let i = 0; i < 9; i++) for (let j = 0; j < 9; j++) {
      ray.setFromCamera(new THREE.Vector2(-0.8 + 0.2 * i, -0.8 + 0.2 * j), this.camera);
      if (ray.intersectObjects(targets, true).length) hits++;
    }
    return hits / 81;
  }
}

function isSoftwareGl(r: THREE.WebGLRenderer): boolean {
  const gl = r.getContext();
  const info = gl.getExtension("WEBGL_debug_renderer_info");
  const name = String(info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER));
  return /swiftshader|llvmpipe|software/i.test(name);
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
