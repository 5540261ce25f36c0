// The 3D view: one THREE.Points per scan (map frame, z up), orbit and pan, colour modes,
// highlighted segments, picking by ray cast, OctoMap voxels and a robot pose arrow.
// It renders on demand (after a change), not in a loop, to stay light on software WebGL.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { NONE_RGB } from './colors.js';

const BACKGROUND = 0x0b0f16;
const POINT_SIZE_PX = 3;
const CLICK_SLOP_PX = 5;
const DIM = 0.15;

/** The 3D map view inside a host element. */
export class MapView {
  /**
   * @param {HTMLElement} host the element the canvas fills
   * @param {{onPick: function({segment:number, scan:number, point:number[]}|null)}} handlers
   */
  constructor(host, { onPick } = {}) {
    this.host = host;
    this.onPick = onPick || (() => {});
    this.renderer = new THREE.WebGLRenderer({ antialias: false, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    this.renderer.setClearColor(BACKGROUND, 1);
    host.append(this.renderer.domElement);

    this.scene = new THREE.Scene();
    this.camera = new THREE.PerspectiveCamera(55, 1, 0.02, 500);
    this.camera.up.set(0, 0, 1);
    this.camera.position.set(-3, -2, 3);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.screenSpacePanning = true;
    this.controls.addEventListener('change', () => this.requestRender());

    this.addHelpers();
    this.clouds = [];
    this.coloring = { mode: 'rgb' };
    this.highlight = null;
    this.voxelMesh = null;
    this.robotArrow = null;
    this.frames = 0;
    this.pending = false;

    this.raycaster = new THREE.Raycaster();
    this.listenPointer();
    new ResizeObserver(() => this.resize()).observe(host);
    this.resize();
  }

  addHelpers() {
    const grid = new THREE.GridHelper(20, 40, 0x334055, 0x1d2636);
    grid.rotation.x = Math.PI / 2; // GridHelper lies in XZ; the map's ground is XY
    this.scene.add(grid);
    this.scene.add(new THREE.AxesHelper(0.5));
  }

  listenPointer() {
    const canvas = this.renderer.domElement;
    let down = null;
    canvas.addEventListener('pointerdown', (e) => { down = { x: e.clientX, y: e.clientY }; });
    canvas.addEventListener('pointerup', (e) => {
      if (!down) return;
      const moved = Math.hypot(e.clientX - down.x, e.clientY - down.y);
      down = null;
      if (moved <= CLICK_SLOP_PX && e.button === 0) this.onPick(this.pick(e.clientX, e.clientY));
    });
  }

  resize() {
    const w = Math.max(1, this.host.clientWidth);
    const h = Math.max(1, this.host.clientHeight);
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.requestRender();
  }

  /** Draws at the next animation frame (once, however often it is asked). */
  requestRender() {
    if (this.pending) return;
    this.pending = true;
    requestAnimationFrame(() => {
      this.pending = false;
      this.renderNow();
    });
  }

  renderNow() {
    this.renderer.render(this.scene, this.camera);
    this.frames += 1;
    this.host.dataset.frames = String(this.frames);
  }

  /** Removes every cloud. */
  clear() {
    for (const c of this.clouds) {
      this.scene.remove(c.points);
      c.points.geometry.dispose();
      c.points.material.dispose();
    }
    this.clouds = [];
    this.host.dataset.points = '0';
    this.requestRender();
  }

  /** Adds one scan's parsed cloud ({positions, segments, colors}). */
  addCloud(scanId, cloud) {
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(cloud.positions, 3));
    const colors = new Float32Array(cloud.positions.length);
    geometry.setAttribute('color', new THREE.BufferAttribute(colors, 3));
    geometry.computeBoundingBox();
    geometry.computeBoundingSphere();
    const material = new THREE.PointsMaterial({
      size: POINT_SIZE_PX * this.renderer.getPixelRatio(),
      sizeAttenuation: false,
      vertexColors: true,
    });
    const points = new THREE.Points(geometry, material);
    points.userData.scanId = scanId;
    this.scene.add(points);
    const entry = { scanId, points, segments: cloud.segments, rgb: cloud.colors };
    this.clouds.push(entry);
    this.paint(entry);
    this.host.dataset.points = String(this.pointCount());
    this.requestRender();
  }

  pointCount() {
    return this.clouds.reduce((n, c) => n + c.segments.length, 0);
  }

  /**
   * Sets how points are coloured: {mode: 'rgb'} (the camera's colours) or
   * {mode: 'segment', colorOf: segmentId -> [r,g,b]}.
   */
  setColoring(coloring) {
    this.coloring = coloring;
    this.repaint();
  }

  /** Highlights these segment ids (others are dimmed); null or empty clears. */
  setHighlight(ids) {
    this.highlight = ids && ids.size ? ids : null;
    this.repaint();
  }

  repaint() {
    for (const c of this.clouds) this.paint(c);
    this.requestRender();
  }

  paint(cloud) {
    const out = cloud.points.geometry.getAttribute('color');
    const dst = out.array;
    const { segments, rgb } = cloud;
    const byRgb = this.coloring.mode === 'rgb';
    const cache = new Map();
    const colorOf = (seg) => {
      let c = cache.get(seg);
      if (!c) {
        c = seg < 0 ? NONE_RGB : this.coloring.colorOf(seg) || NONE_RGB;
        cache.set(seg, c);
      }
      return c;
    };
    const hl = this.highlight;
    for (let i = 0; i < segments.length; i += 1) {
      const seg = segments[i];
      let r;
      let g;
      let b;
      if (byRgb) {
        r = rgb[3 * i]; g = rgb[3 * i + 1]; b = rgb[3 * i + 2];
      } else {
        const c = colorOf(seg);
        r = c[0]; g = c[1]; b = c[2];
      }
      if (hl) {
        if (hl.has(seg)) {
          r += (1 - r) * 0.5; g += (1 - g) * 0.5; b += (1 - b) * 0.5;
        } else {
          r *= DIM; g *= DIM; b *= DIM;
        }
      }
      dst[3 * i] = r; dst[3 * i + 1] = g; dst[3 * i + 2] = b;
    }
    out.needsUpdate = true;
  }

  /** The segment under a client pixel, or null. */
  pick(clientX, clientY) {
    if (!this.clouds.length) return null;
    const rect = this.renderer.domElement.getBoundingClientRect();
    const ndc = new THREE.Vector2(
      ((clientX - rect.left) / rect.width) * 2 - 1,
      -((clientY - rect.top) / rect.height) * 2 + 1,
    );
    this.raycaster.setFromCamera(ndc, this.camera);
    const distance = this.camera.position.distanceTo(this.controls.target);
    const worldPerPixel = (2 * distance * Math.tan((this.camera.fov * Math.PI) / 360)) / rect.height;
    this.raycaster.params.Points.threshold = Math.max(0.005, worldPerPixel * 4);
    const hits = this.raycaster.intersectObjects(this.clouds.map((c) => c.points), false);
    for (const hit of hits) {
      const cloud = this.clouds.find((c) => c.points === hit.object);
      const segment = cloud.segments[hit.index];
      if (segment >= 0) return { segment, scan: cloud.scanId, point: hit.point.toArray() };
    }
    return null;
  }

  /** Frames every cloud in the view. */
  fit() {
    const box = new THREE.Box3();
    for (const c of this.clouds) box.union(c.points.geometry.boundingBox);
    if (box.isEmpty()) return;
    const centre = box.getCenter(new THREE.Vector3());
    const radius = Math.max(0.5, box.getSize(new THREE.Vector3()).length() / 2);
    const dist = (radius / Math.sin((this.camera.fov * Math.PI) / 360)) * 0.55;
    this.controls.target.copy(centre);
    const dir = new THREE.Vector3(-0.75, -0.35, 0.65).normalize();
    this.camera.position.copy(centre).addScaledVector(dir, dist);
    this.camera.near = Math.max(0.01, dist / 500);
    this.camera.far = dist * 20;
    this.camera.updateProjectionMatrix();
    this.controls.update();
    this.requestRender();
  }

  /** Moves the orbit centre to a point, keeping the viewing direction. */
  focus([x, y, z]) {
    const offset = this.camera.position.clone().sub(this.controls.target);
    this.controls.target.set(x, y, z);
    this.camera.position.set(x, y, z).add(offset);
    this.controls.update();
    this.requestRender();
  }

  /** Shows occupied voxel centres as boxes of the map's resolution; null hides them. */
  setVoxels(centres, resolution) {
    if (this.voxelMesh) {
      this.scene.remove(this.voxelMesh);
      this.voxelMesh.geometry.dispose();
      this.voxelMesh.material.dispose();
      this.voxelMesh = null;
    }
    if (centres && centres.length) {
      const size = resolution * 0.92;
      const geometry = new THREE.BoxGeometry(size, size, size);
      const material = new THREE.MeshBasicMaterial({
        transparent: true, opacity: 0.35, depthWrite: false,
      });
      const mesh = new THREE.InstancedMesh(geometry, material, centres.length);
      const m = new THREE.Matrix4();
      const color = new THREE.Color();
      let zMin = Infinity;
      let zMax = -Infinity;
      for (const c of centres) { zMin = Math.min(zMin, c[2]); zMax = Math.max(zMax, c[2]); }
      centres.forEach((c, i) => {
        m.makeTranslation(c[0], c[1], c[2]);
        mesh.setMatrixAt(i, m);
        const t = zMax > zMin ? (c[2] - zMin) / (zMax - zMin) : 0;
        color.setHSL(0.58 - 0.5 * t, 0.55, 0.55);
        mesh.setColorAt(i, color);
      });
      mesh.instanceMatrix.needsUpdate = true;
      if (mesh.instanceColor) mesh.instanceColor.needsUpdate = true;
      this.voxelMesh = mesh;
      this.scene.add(mesh);
    }
    this.requestRender();
  }

  /** Shows the robot pose of a candidates query as an arrow; null hides it. */
  setRobotPose(pose) {
    if (this.robotArrow) {
      this.scene.remove(this.robotArrow);
      this.robotArrow.dispose();
      this.robotArrow = null;
    }
    if (pose) {
      const dir = new THREE.Vector3(Math.cos(pose.yaw), Math.sin(pose.yaw), 0);
      this.robotArrow = new THREE.ArrowHelper(dir, new THREE.Vector3(pose.x, pose.y, 0.02), 0.6,
        0x3fbf7f, 0.18, 0.12);
      this.scene.add(this.robotArrow);
    }
    this.requestRender();
  }
}
