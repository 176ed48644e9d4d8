// armbook's live views: real MuJoCo (the official WebAssembly build) in the exported HTML book.
//
// The page holds, next to each pre-rendered scrubber, a <div class="armbook-live" data-spec=...>
// written by armbook.live at build time: the model's name, the sliders (names, ranges, units as
// in JupyterLab), the start qpos, the camera and the readouts. The models' MJCF text comes from
// _static/armbook-models.js (window.ARMBOOK_MODELS). This script starts MuJoCo once per page,
// builds the sliders, draws with three.js and reads the tool pose out; a slider move writes
// qpos, runs mj_kinematics (and mj_comPos + mj_jacSite for the σ readouts, the IK for the
// target sliders) and redraws once. Where WebGL or the script is missing, the scrubber stays.
import loadMujoco from "@mujoco/mujoco";
import wasmBinary from "../build/mujoco.wasm";
import { solveIK } from "./ik.js";
import { leftSingular3, matToQuat, singularValues } from "./linalg.js";
import { ModelScene } from "./scene.js";
import { BufferAttribute, BufferGeometry, Points, PointsMaterial } from "three";

const TRACE_POINTS = 20000;
import { attachDrag } from "./drag.js";

let engine = null;
function mujoco() {
  // wasmBinary: the bytes are inside this script (file:// pages cannot fetch); locateFile keeps
  // the loader away from import.meta.url, which a classic script does not have.
  engine ||= loadMujoco({ wasmBinary, locateFile: (path) => path, print: () => {}, printErr: (t) => console.warn(t) });
  return engine;
}

const models = new Map();
function compiled(mj, name) {
  if (!models.has(name)) {
    const xml = (window.ARMBOOK_MODELS || {})[name];
    if (!xml) throw new Error(`the model ${name} is not in _static/armbook-models.js`);
    models.set(name, mj.MjModel.from_xml_string(xml));
  }
  return models.get(name);
}

// A sentence of the page in the reader's language: spec.text (written by armbook.live at build
// time, translated there) with its {name} placeholders filled in.
const T = (text, key, vals = {}) => text[key].replace(/\{(\w+)\}/g, (m, k) => (k in vals ? String(vals[k]) : m));
const fmt = (v, d) => (Math.abs(v) < 0.5 * 10 ** -d ? 0 : v).toFixed(d);
const el = (tag, attrs = {}, text = "") => {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (text) e.textContent = text;
  return e;
};

class LiveDemo {
  constructor(mj, root, spec) {
    this.mj = mj; this.root = root; this.spec = spec;
    // a view that moves the model's base (body_pos, body_quat) gets a model of its own
    this.model = spec.base ? mj.MjModel.from_xml_string(window.ARMBOOK_MODELS[spec.model]) : compiled(mj, spec.model);
    this.data = new mj.MjData(this.model);
    this.scratch = new mj.MjData(this.model); // for the IK comparisons of the tests
    const qpos = this.data.qpos;
    spec.qpos.forEach((v, i) => { qpos[i] = v; });
    this.site = mj.mj_name2id(this.model, mj.mjtObj.mjOBJ_SITE.value, spec.site);
    const nv = this.model.nv;
    this.jacp = new mj.DoubleBuffer(3 * nv);
    this.jacr = new mj.DoubleBuffer(3 * nv);
    this.redraws = 0;
    this.build();
  }

  build() {
    const { spec, root } = this;
    const box = el("div", { class: "armbook-live-box", style: "display:flex;flex-wrap:wrap;gap:10px;align-items:flex-start" });
    this.canvas = el("canvas", { class: "armbook-live-canvas", width: spec.width, height: spec.height,
      style: `width:${spec.width}px;max-width:100%;border:1px solid #ccc;touch-action:none`, "aria-label": spec.title });
    const side = el("div", { class: "armbook-live-controls" });
    this.inputs = [];
    for (const s of spec.sliders) {
      const row = el("div", { style: "display:flex;align-items:center;gap:6px;font-family:monospace;font-size:90%" });
      const label = el("label", { style: "width:130px" }, s.label);
      const input = el("input", { type: "range", class: "armbook-live-slider", "data-name": s.name, min: s.min, max: s.max,
        step: s.step, value: s.value, style: "width:240px", "aria-label": s.label });
      const shown = (x) => (s.path ? s.values[Math.round(x)] : Number(x)).toFixed(s.decimals);
      const out = el("output", { style: "width:70px;text-align:right" }, shown(s.value));
      input.addEventListener("input", () => { out.textContent = shown(input.value); this.moved(s, input); });
      row.append(label, input, out);
      side.append(row);
      this.inputs.push({ s, input, out });
    }
    this.readout = el("div", { class: "armbook-live-readout", style: "font-family:monospace;font-size:90%;line-height:1.4;margin-top:6px" });
    side.append(this.readout);
    box.append(this.canvas, side);
    root.querySelector(".armbook-live-view").append(box);
    this.view = new ModelScene(this.canvas, this.model, this.cameraSpec(), spec.width, spec.height);
    this.lines = (spec.lines || []).map((l) => ({ ...l, mesh: this.view.addSegment(l.radius, l.rgba) }));
    if (spec.ellipsoid) {
      const e = spec.ellipsoid;
      this.ellipsoid = this.view.addSphere(1, e.rgba);
      this.ellipsoid.matrixAutoUpdate = false;
      this.arrows = e.axes_rgba.map((rgba) => this.view.addSegment(0.005, rgba));
    }
    if (spec.trace) {
      this.trace = { geometry: new BufferGeometry(), n: 0 };
      this.trace.geometry.setAttribute("position", new BufferAttribute(new Float32Array(3 * TRACE_POINTS), 3));
      this.trace.geometry.setDrawRange(0, 0);
      this.view.scene.add(new Points(this.trace.geometry, new PointsMaterial({ color: 0xd01010, size: 3, sizeAttenuation: false })));
    }
    if (spec.hold) this.hold = this.view.addSphere(spec.hold.radius, spec.hold.rgba);
    if (spec.base) this.buildBase(spec.base);
    if (spec.solutions) this.goal = this.view.addSphere(0.018, [1.0, 0.55, 0.0, 0.8]);
    if (spec.ik) {
      this.target = Float64Array.from(spec.ik.target);
      this.marker = this.view.addSphere(0.03, [0.1, 0.75, 0.2, 1]);
      attachDrag(this.canvas, this.view, () => this.target, (p) => this.setTarget(p));
      this.solve();
    }
    this.update();
  }

  cameraSpec() {
    const c = this.spec.camera;
    if (c.name) {
      const id = this.mj.mj_name2id(this.model, this.mj.mjtObj.mjOBJ_CAMERA.value, c.name);
      return { id, fovy: this.model.cam_fovy[id] };
    }
    return c;
  }

  moved(s, input) {
    const v = Number(input.value);
    if (s.path) {
      // a stored path of configurations (computed by the Python library at build time): the slider
      // picks one; with trace_between every configuration passed over joins the trace
      const i = Math.round(v), qpos = this.data.qpos, last = this.pathIndex ?? s.start ?? 0;
      if (s.trace_between && this.trace) {
        const stepDir = i >= last ? 1 : -1;
        for (let k = last + stepDir; k !== i; k += stepDir) {
          s.path[k].forEach((x, j) => { qpos[s.qpos[j]] = x; });
          this.mj.mj_kinematics(this.model, this.data);
          this.addTracePoint(Array.from(this.data.site_xpos.slice(3 * this.site, 3 * this.site + 3)));
        }
      }
      s.path[i].forEach((x, j) => { qpos[s.qpos[j]] = x; });
      this.pathIndex = i;
      this.pathSlider = s;
      for (const { s: o, input: oin, out } of this.inputs) { // the joint sliders follow the path
        if (o.path || o.target !== undefined || !o.qpos.length) continue;
        const x = o.unit === "deg" ? (qpos[o.qpos[0]] * 180) / Math.PI : qpos[o.qpos[0]];
        oin.value = x;
        out.textContent = x.toFixed(o.decimals);
      }
    } else if (s.base !== undefined) {
      this.baseValues[s.base] = v;
      this.placeBase();
    } else if (s.target !== undefined) {
      this.target[s.target] = v;
      this.solve();
    } else {
      const q = s.unit === "deg" ? (v * Math.PI) / 180 : v;
      const qpos = this.data.qpos;
      for (const a of s.qpos) qpos[a] = q;
    }
    this.update();
  }

  // The movable base (chapter 2): the pedestal and turret drawn translucent, the world, base and
  // tool frames as arrows, the pick point as a sphere; sliders write body_pos/body_quat of the
  // root body, as armbook.base.MovableBase does.
  buildBase(b) {
    this.baseValues = [0, 0, 0];
    for (const [i, mesh] of this.view.geoms) {
      if (!b.fade_bodies.includes(this.model.geom_bodyid[i])) continue;
      mesh.material = mesh.material.clone();
      Object.assign(mesh.material, { transparent: true, opacity: b.fade, depthWrite: false });
    }
    const axes = [[0.9, 0.1, 0.1], [0.1, 0.75, 0.1], [0.1, 0.2, 0.9]];
    this.frames = b.frames.map((f) => ({ ...f, meshes: axes.map((c) => this.view.addSegment(f.radius, [...c, f.alpha])) }));
    this.pick = this.view.addSphere(b.pick_marker.radius, b.pick_marker.rgba);
    this.placeBase();
  }

  placeBase() {
    const [x, y, yawDeg] = this.baseValues, b = this.spec.base.body, half = (yawDeg * Math.PI) / 360;
    const pos = this.model.body_pos, quat = this.model.body_quat;
    [pos[3 * b], pos[3 * b + 1], pos[3 * b + 2]] = [x, y, 0];
    [quat[4 * b], quat[4 * b + 1], quat[4 * b + 2], quat[4 * b + 3]] = [Math.cos(half), 0, 0, Math.sin(half)];
  }

  // T_world_base as MuJoCo computed it (the root body's frame), the pick point in the world, the TCP in the base.
  baseNumbers(p_tcp) {
    const b = this.spec.base.body, d = this.data;
    const R = Array.from(d.xmat.slice(9 * b, 9 * b + 9)), t = Array.from(d.xpos.slice(3 * b, 3 * b + 3));
    const pk = this.spec.base.pick, rel = [0, 1, 2].map((k) => p_tcp[k] - t[k]);
    return { R, t, pick_world: [0, 1, 2].map((r) => R[3 * r] * pk[0] + R[3 * r + 1] * pk[1] + R[3 * r + 2] * pk[2] + t[r]),
             tcp_base: [0, 1, 2].map((c) => R[c] * rel[0] + R[3 + c] * rel[1] + R[6 + c] * rel[2]) };
  }

  placeFrames(v) {
    const poses = { world: { R: [1, 0, 0, 0, 1, 0, 0, 0, 1], t: [0, 0, 0] }, base: v.base, tool: { R: v.R, t: v.p } };
    for (const f of this.frames) {
      const { R, t } = poses[f.frame];
      f.meshes.forEach((mesh, k) => ModelScene.placeSegment(mesh, t, [0, 1, 2].map((r) => t[r] + f.length * R[3 * r + k])));
    }
    this.pick.position.set(...v.base.pick_world);
  }

  setTarget(p) {
    for (const { s, input, out } of this.inputs) {
      if (s.target === undefined) continue;
      const v = Math.min(Math.max(p[s.target], s.min), s.max);
      this.target[s.target] = v;
      input.value = v;
      out.textContent = v.toFixed(s.decimals);
    }
    this.solve();
    this.update();
  }

  // The arm as the IK sees it: q of the IK joints in and out of a given MjData.
  arm(data) {
    const { mj, model } = this, ik = this.spec.ik, n = ik.qpos.length, nv = model.nv;
    return {
      kinematics: (q) => {
        const qpos = data.qpos;
        for (let i = 0; i < n; i++) qpos[ik.qpos[i]] = q[i];
        mj.mj_kinematics(model, data);
        mj.mj_comPos(model, data);
      },
      sitePos: () => Array.from(data.site_xpos.slice(3 * this.site, 3 * this.site + 3)),
      jacobian: () => {
        mj.mj_jacSite(model, data, this.jacp, this.jacr, this.site);
        const full = this.jacp.GetView(), J = new Float64Array(3 * n);
        for (let r = 0; r < 3; r++) for (let i = 0; i < n; i++) J[r * n + i] = full[r * nv + ik.dofs[i]];
        return J;
      },
    };
  }

  solve(target = this.target, data = this.data, q0 = null) {
    const ik = this.spec.ik;
    const start = q0 || ik.qpos.map((a) => data.qpos[a]);
    const result = solveIK(this.arm(data), ik.joints, target, start, ik.options);
    if (data === this.data) this.ikResult = result;
    return result;
  }

  jacobians() {
    const { mj, model, data } = this, dofs = this.spec.jac_dofs, n = dofs.length, nv = model.nv;
    mj.mj_comPos(model, data);
    mj.mj_jacSite(model, data, this.jacp, this.jacr, this.site);
    const p = this.jacp.GetView(), r = this.jacr.GetView();
    const Jp = new Float64Array(3 * n), J6 = new Float64Array(6 * n);
    for (let row = 0; row < 3; row++) for (let i = 0; i < n; i++) {
      Jp[row * n + i] = J6[row * n + i] = p[row * nv + dofs[i]];
      J6[(row + 3) * n + i] = r[row * nv + dofs[i]];
    }
    return { Jp, J6, n };
  }

  // The numbers behind the readout (the tests read them too).
  values() {
    const { data, site } = this;
    const p = Array.from(data.site_xpos.slice(3 * site, 3 * site + 3));
    const R = Array.from(data.site_xmat.slice(9 * site, 9 * site + 9));
    const out = { p, R, quat: matToQuat(R), qpos: Array.from(data.qpos) };
    if (this.spec.jac_dofs) {
      const { Jp, J6, n } = this.jacobians();
      out.sigma_pos = singularValues(Jp, 3, n);
      out.w_pos = out.sigma_pos.reduce((a, b) => a * b, 1);
      out.sigma6 = singularValues(J6, 6, n);
    }
    if (this.ikResult) out.ik = this.ikResult;
    if (this.spec.base) out.base = this.baseNumbers(p);
    return out;
  }

  update() {
    const t0 = performance.now();
    const { mj, model, data } = this;
    mj.mj_kinematics(model, data);
    mj.mj_camlight(model, data); // camera poses (not part of mj_kinematics)
    const v = this.values();
    for (const l of this.lines) {
      const a = data.xanchor.slice(3 * l.joint, 3 * l.joint + 3), ax = data.xaxis.slice(3 * l.joint, 3 * l.joint + 3);
      ModelScene.placeSegment(l.mesh, [0, 1, 2].map((k) => a[k] - l.half * ax[k]), [0, 1, 2].map((k) => a[k] + l.half * ax[k]));
    }
    if (this.ellipsoid) this.placeEllipsoid(v);
    if (this.trace) this.addTracePoint(v.p);
    if (this.hold) this.hold.position.set(...this.spec.hold.p);
    if (v.base) this.placeFrames(v);
    if (this.goal) this.goal.position.set(...this.spec.solutions.target);
    if (this.marker) {
      this.marker.position.set(...this.target);
      this.marker.material.color.setRGB(...(this.ikResult.success ? [0.1, 0.75, 0.2] : [0.85, 0.1, 0.1]));
    }
    this.view.draw(data);
    this.readout.innerHTML = this.readoutHtml(v);
    this.redraws += 1;
    this.lastUpdateMs = performance.now() - t0;
    this.root.dataset.redraws = String(this.redraws);
  }

  addTracePoint(p) {
    if (this.trace.n >= TRACE_POINTS) return;
    this.trace.geometry.attributes.position.array.set(p, 3 * this.trace.n++);
    this.trace.geometry.attributes.position.needsUpdate = true;
    this.trace.geometry.setDrawRange(0, this.trace.n);
  }

  // The position ellipsoid {J_pos q̇ : |q̇| = 1} at the TCP, scaled, and its semi-axes σ_i u_i.
  placeEllipsoid(v) {
    const { sigma, U } = leftSingular3(this.jacobians().Jp, this.spec.jac_dofs.length), k = this.spec.ellipsoid.scale, p = v.p;
    const a = U.map((u, i) => u.map((x) => x * k * Math.max(sigma[i], 1e-4)));
    this.ellipsoid.matrix.set(a[0][0], a[1][0], a[2][0], p[0], a[0][1], a[1][1], a[2][1], p[1], a[0][2], a[1][2], a[2][2], p[2], 0, 0, 0, 1);
    this.ellipsoid.matrixWorldNeedsUpdate = true;
    this.arrows.forEach((mesh, i) => ModelScene.placeSegment(mesh, p, [0, 1, 2].map((j) => p[j] + k * sigma[i] * U[i][j])));
  }

  readoutHtml(v) {
    const parts = [], text = this.spec.text;
    const list = (xs, d) => xs.map((x) => fmt(x, d)).join(", ");
    if (this.spec.ik) {
      const r = v.ik, deg = r.q.map((x) => fmt((x * 180) / Math.PI, 0)).join(", ");
      const said = T(text, "ik", { target: list(Array.from(this.target), 2), iterations: r.iterations,
        residual: (r.residual * 1000).toPrecision(3), reason: text[r.reason] ?? r.reason });
      parts.push(`<div><b style="color:${r.success ? "green" : "#c00"}">${T(text, r.success ? "reached" : "not_reached")}</b> ${said}</div>` +
        `<div>q = (${deg}) deg</div><div style='font-size:90%'>${T(text, "drag")}</div>`);
    }
    if (this.spec.solutions) {
      const sol = this.spec.solutions, k = this.pathIndex ?? 0, g = sol.target;
      const d = Math.hypot(v.p[0] - g[0], v.p[1] - g[1], v.p[2] - g[2]);
      parts.push(`<div style="white-space:pre;color:${sol.within_limits[k] ? "inherit" : "#c00"}">` +
        `${T(text, "solution", { k, n: sol.names.length, name: sol.names[k] })}</div>` +
        `<div>${T(text, "target_distance", { d: `<b class="armbook-target-distance">${d.toExponential(1)}</b>` })}</div>`);
    }
    if (v.base) {
      const b = v.base, rows = [0, 3, 6].map((i) => list(b.R.slice(i, i + 3), 3) + `, ${fmt(b.t[i / 3], 3)}`).join("; ");
      parts.push(`<div>${T(text, "pick_base", { p: list(this.spec.base.pick, 3) })}</div>` +
        `<div>${T(text, "pick_world", { p: list(b.pick_world, 3) })}</div>` +
        `<div>${T(text, "tcp_base", { p: list(b.tcp_base, 3) })}</div>` +
        `<div>${T(text, "tcp_world", { p: list(v.p, 3) })}</div>` +
        `<div>T_world_base = [${rows}; 0, 0, 0, 1]</div>`);
    }
    if (this.spec.hold) {
      const h = this.spec.hold.p, drift = Math.hypot(v.p[0] - h[0], v.p[1] - h[1], v.p[2] - h[2]);
      const s = this.pathSlider || this.spec.sliders.find((x) => x.path);
      const i = this.pathIndex ?? s.start;
      parts.push(`<div>${s.name} = ${s.values[i].toFixed(2)} rad &middot; q = (${s.path[i].map((x) => fmt((x * 180) / Math.PI, 1)).join(", ")}) deg</div>` +
        `<div>${T(text, "drift", { drift: `<b class="armbook-drift">${drift.toExponential(1)}</b>` })}</div>`);
    }
    const point = `<b>${T(text, this.spec.site === "end_effector" ? "TCP" : "Tip")}</b>`;
    parts.push(`<div>${T(text, "frame", { point, site: this.spec.site })}</div>` +
      `<div>${T(text, "position", { p: `<span class="tcp-p">${list(v.p, 4)}</span>` })}</div>` +
      `<div>${T(text, "quaternion", { quat: list(v.quat, 4) })}</div>` +
      `<div>${T(text, "rotation", { R: [0, 3, 6].map((i) => list(v.R.slice(i, i + 3), 4)).join("; ") })}</div>`);
    if (v.sigma_pos) {
      const n = this.spec.jac_dofs.length;
      parts.push(`<div>J_pos (3x${n}): &sigma; = (${list(v.sigma_pos, 4)}) m/rad, w = <span class="armbook-w">${fmt(v.w_pos, 5)}</span></div>` +
        `<div>[J_pos; J_rot] (6x${n}): &sigma; = (${list(v.sigma6, 3)})</div>` +
        `<div>${T(text, "smallest", { pos: fmt(v.sigma_pos[v.sigma_pos.length - 1], 4), n,
          six: `<span class="armbook-sigma-min">${fmt(v.sigma6[v.sigma6.length - 1], 4)}</span>` })}` +
        `${v.sigma6[v.sigma6.length - 1] < 0.02 ? T(text, "near_singular") : ""}</div>`);
    }
    return parts.join("");
  }
}

function setStatus(root, state, text) {
  root.dataset.state = state;
  root.querySelector(".armbook-live-status").textContent = text;
  const fallback = root.parentElement.querySelector(".armbook-fallback");
  if (fallback && state === "ready") fallback.open = false;
}

async function start() {
  const roots = Array.from(document.querySelectorAll(".armbook-live"));
  const api = window.armbookLive;
  if (!roots.length) return;
  let mj;
  try {
    const t0 = performance.now();
    mj = await mujoco();
    api.loadMs = performance.now() - t0;
    api.version = mj.mj_versionString();
  } catch (err) {
    for (const root of roots) setStatus(root, "failed", T(JSON.parse(root.dataset.spec).text, "no_mujoco", { error: err.message }));
    throw err;
  }
  api.mujoco = mj;
  for (const root of roots) {
    const text = JSON.parse(root.dataset.spec).text;
    try {
      const probe = document.createElement("canvas");
      if (!probe.getContext("webgl2") && !probe.getContext("webgl")) throw new Error("no WebGL in this browser");
      const demo = new LiveDemo(mj, root, JSON.parse(root.dataset.spec));
      api.demos.push(demo);
      setStatus(root, "ready", T(text, "live", { version: api.version }));
    } catch (err) {
      api.demos.push(null);
      setStatus(root, "failed", T(text, "no_view", { error: err.message }));
    }
  }
  api.liveMs = performance.now();
}

// The test and benchmark hooks: compile a model, run FK on a qpos, solve IK on a demo's arm.
const api = (window.armbookLive = {
  demos: [],
  compile(name) {
    return mujoco().then((mj) => {
      const m = compiled(mj, name);
      return { nq: m.nq, nv: m.nv, nbody: m.nbody, njnt: m.njnt, ngeom: m.ngeom, nsite: m.nsite };
    });
  },
  forward(name, qposList) {
    return mujoco().then((mj) => {
      const m = compiled(mj, name), d = new mj.MjData(m), out = [];
      for (const qpos of qposList) {
        const view = d.qpos;
        qpos.forEach((v, i) => { view[i] = v; });
        mj.mj_kinematics(m, d);
        out.push({ xpos: Array.from(d.xpos), xmat: Array.from(d.xmat), site_xpos: Array.from(d.site_xpos), site_xmat: Array.from(d.site_xmat) });
      }
      d.delete();
      return out;
    });
  },
  solveMany(k, targets, q0) {
    const demo = api.demos[k];
    return targets.map((t) => {
      const r = demo.solve(t, demo.scratch, q0);
      return { q: r.q, success: r.success, iterations: r.iterations, reason: r.reason, residual: r.residual };
    });
  },
});
api.ready = new Promise((resolve) => {
  const go = () => start().then(resolve, (err) => { console.warn(err); resolve(); });
  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", go); else go();
});
