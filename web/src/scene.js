// Drawing a MuJoCo model with three.js: one mesh per visible geom (and per visible site), placed
// from data.geom_xpos / geom_xmat after mj_kinematics; the camera is a camera of the model or a
// MuJoCo free camera (lookat, distance, azimuth, elevation); a head light as in MuJoCo.
import {
  AmbientLight, BoxGeometry, CapsuleGeometry, Color, CylinderGeometry, DirectionalLight, Matrix4, Mesh,
  MeshBasicMaterial, MeshLambertMaterial, PerspectiveCamera, PlaneGeometry, Scene, SphereGeometry, SRGBColorSpace, Vector3, WebGLRenderer,
} from "three";

const GEOM = { PLANE: 0, HFIELD: 1, SPHERE: 2, CAPSULE: 3, ELLIPSOID: 4, CYLINDER: 5, BOX: 6 };
const VISIBLE_GROUPS = 3; // MuJoCo's default mjvOption shows geom and site groups 0, 1 and 2

function geometryFor(type, size) {
  let g;
  switch (type) {
    case GEOM.PLANE: g = new PlaneGeometry(2 * (size[0] || 5), 2 * (size[1] || 5)); break;
    case GEOM.SPHERE: g = new SphereGeometry(size[0], 20, 14); break;
    case GEOM.ELLIPSOID: g = new SphereGeometry(1, 20, 14); g.scale(size[0], size[1], size[2]); break;
    case GEOM.CAPSULE: g = new CapsuleGeometry(size[0], 2 * size[1], 6, 16); g.rotateX(Math.PI / 2); break;
    case GEOM.CYLINDER: g = new CylinderGeometry(size[0], size[0], 2 * size[1], 24); g.rotateX(Math.PI / 2); break;
    case GEOM.BOX: g = new BoxGeometry(2 * size[0], 2 * size[1], 2 * size[2]); break;
    default: return null; // height fields and meshes: not in the book's models
  }
  return g;
}

// Lit (Lambert) for the arm; flat for planes (floor, walls): a plane under a directional head
// light has one shade anyway, and a lit full-screen plane costs most of a software-rendered frame.
function material(rgba, flat = false) {
  const color = new Color().setRGB(rgba[0] * (flat ? 0.92 : 1), rgba[1] * (flat ? 0.92 : 1), rgba[2] * (flat ? 0.92 : 1), SRGBColorSpace);
  const m = flat ? new MeshBasicMaterial({ color }) : new MeshLambertMaterial({ color });
  if (rgba[3] < 1) { m.transparent = true; m.opacity = rgba[3]; m.depthWrite = false; }
  return m;
}

export function placeMesh(mesh, pos, mat, i) {
  const p = 3 * i, r = 9 * i;
  mesh.matrix.set(mat[r], mat[r + 1], mat[r + 2], pos[p], mat[r + 3], mat[r + 4], mat[r + 5], pos[p + 1],
    mat[r + 6], mat[r + 7], mat[r + 8], pos[p + 2], 0, 0, 0, 1);
  mesh.matrixWorldNeedsUpdate = true;
}

export class ModelScene {
  constructor(canvas, model, camera, width, height) {
    this.model = model;
    this.renderer = new WebGLRenderer({ canvas, antialias: false, preserveDrawingBuffer: true, alpha: true });
    this.renderer.setPixelRatio(1);
    this.renderer.setSize(width, height, false);
    this.canvas = canvas;
    this.scene = new Scene();
    this.scene.add(new AmbientLight(0xffffff, 1.1));
    // The planes (floor, walls) do not move, and neither does a camera fixed in the world: they are
    // drawn once, into the canvas's CSS background, and each frame draws only the arm on top
    // (a full-canvas plane is most of the cost of a software-rendered frame).
    this.backdrop = new Scene();
    this.backdrop.background = new Color().setRGB(0.93, 0.94, 0.96, SRGBColorSpace);
    this.staticBackdrop = camera.id === undefined || model.cam_bodyid[camera.id] === 0;
    this.cameraSpec = camera || {};
    this.camera = new PerspectiveCamera(45, width / height, 0.01, 50);
    const head = new DirectionalLight(0xffffff, 1.6);
    head.position.set(0, 0, 0);
    head.target.position.set(0, 0, -1);
    this.camera.add(head, head.target);
    this.scene.add(this.camera);
    this.geoms = [];
    const type = model.geom_type, size = model.geom_size, group = model.geom_group;
    const rgba = model.geom_rgba, matid = model.geom_matid, matRgba = model.mat_rgba;
    for (let i = 0; i < model.ngeom; i++) {
      const c = matid[i] >= 0 ? Array.from(matRgba.slice(4 * matid[i], 4 * matid[i] + 4)) : Array.from(rgba.slice(4 * i, 4 * i + 4));
      if (group[i] >= VISIBLE_GROUPS || c[3] === 0) continue;
      const g = geometryFor(type[i], size.slice(3 * i, 3 * i + 3));
      if (!g) continue;
      const mesh = new Mesh(g, material(c, type[i] === GEOM.PLANE));
      mesh.matrixAutoUpdate = false;
      (type[i] === GEOM.PLANE && this.staticBackdrop ? this.backdrop : this.scene).add(mesh);
      this.geoms.push([i, mesh]);
    }
    this.sites = [];
    const stype = model.site_type, ssize = model.site_size, sgroup = model.site_group, srgba = model.site_rgba;
    for (let i = 0; i < model.nsite; i++) {
      if (sgroup[i] >= VISIBLE_GROUPS || srgba[4 * i + 3] === 0) continue;
      const g = geometryFor(stype[i], ssize.slice(3 * i, 3 * i + 3));
      if (!g) continue;
      const mesh = new Mesh(g, material(Array.from(srgba.slice(4 * i, 4 * i + 4))));
      mesh.matrixAutoUpdate = false;
      this.scene.add(mesh);
      this.sites.push([i, mesh]);
    }
    this.extras = [];
  }

  // A marker (sphere) or a segment (cylinder between two points) drawn on top of the model.
  addSphere(radius, rgba) {
    const mesh = new Mesh(new SphereGeometry(radius, 20, 14), material(rgba));
    this.scene.add(mesh);
    return mesh;
  }

  addSegment(radius, rgba) {
    const g = new CylinderGeometry(radius, radius, 1, 12);
    g.translate(0, 0.5, 0);
    const mesh = new Mesh(g, material(rgba));
    mesh.matrixAutoUpdate = false;
    this.scene.add(mesh);
    return mesh;
  }

  static placeSegment(mesh, a, b) {
    const d = new Vector3(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
    const len = d.length() || 1e-9;
    const y = d.clone().divideScalar(len);
    const helper = Math.abs(y.z) < 0.9 ? new Vector3(0, 0, 1) : new Vector3(1, 0, 0);
    const x = new Vector3().crossVectors(y, helper).normalize();
    const z = new Vector3().crossVectors(x, y);
    mesh.matrix.set(x.x, y.x * len, z.x, a[0], x.y, y.y * len, z.y, a[1], x.z, y.z * len, z.z, a[2], 0, 0, 0, 1);
    mesh.matrixWorldNeedsUpdate = true;
  }

  // Place every geom, site and the camera from the current kinematics, and render.
  draw(data) {
    const gx = data.geom_xpos, gm = data.geom_xmat;
    for (const [i, mesh] of this.geoms) placeMesh(mesh, gx, gm, i);
    const sx = data.site_xpos, sm = data.site_xmat;
    for (const [i, mesh] of this.sites) placeMesh(mesh, sx, sm, i);
    this.placeCamera(data);
    if (this.staticBackdrop && !this.backdropDrawn) {
      for (const [i, mesh] of this.geoms) if (mesh.parent === this.backdrop) placeMesh(mesh, gx, gm, i);
      this.renderer.render(this.backdrop, this.camera);
      this.canvas.style.backgroundImage = `url(${this.canvas.toDataURL("image/png")})`;
      this.canvas.style.backgroundSize = "100% 100%";
      this.renderer.setClearColor(0x000000, 0);
      this.backdropDrawn = true;
    }
    this.renderer.render(this.scene, this.camera);
  }

  placeCamera(data) {
    const spec = this.cameraSpec;
    if (spec.id !== undefined) {
      const p = data.cam_xpos, m = data.cam_xmat, i = spec.id;
      this.camera.fov = spec.fovy;
      this.camera.matrixAutoUpdate = false;
      placeMesh(this.camera, p, m, i); // MuJoCo cameras look along -z with y up, as three.js cameras do
      this.camera.updateMatrixWorld(true);
    } else {
      const az = (spec.azimuth * Math.PI) / 180, el = (spec.elevation * Math.PI) / 180;
      const f = [Math.cos(el) * Math.cos(az), Math.cos(el) * Math.sin(az), Math.sin(el)];
      const l = spec.lookat;
      this.camera.fov = spec.fovy;
      this.camera.position.set(l[0] - spec.distance * f[0], l[1] - spec.distance * f[1], l[2] - spec.distance * f[2]);
      this.camera.up.set(0, 0, 1);
      this.camera.lookAt(l[0], l[1], l[2]);
      this.camera.updateMatrixWorld(true);
    }
    this.camera.updateProjectionMatrix();
  }
}

export { Matrix4, Vector3 };
