// Plays an episode's replay.json (written by hire_explore --replay; format in docs/replay.md):
// the occupied voxels as the map learnt them, the UAV and its flown path, the path it was
// flying, HIRE's frontier circles, the planner's roadmap and the people, under a time slider.
//
// The state at frame k is the frames 0..k applied in order; stepping back undoes frames, so
// seeking costs the frames between, not the mission. window.hireReplay is the page's interface
// for tests (tests/web/test_replay.mjs).
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

const COLORS = { flown: 0xe04040, path: 0x40d060, roadmap: 0x4a8cff, frontier: 0xff40ff,
                 person: 0xffa040, uav: 0xffffff, background: 0x1d2026 };

/// The replay decoded: per frame its time, pose and changes; the roadmap's node table; and
/// for the path and the frontiers (written only when they change) the frame that last wrote
/// them, for every frame.
function decode(replay) {
  const frames = replay.frames;
  if (replay.format !== 'hire-replay' || !Array.isArray(frames) || frames.length === 0)
    throw new Error('not a HIRE replay (format hire-replay with frames)');
  const nodes = new Map();
  let pathFrom = -1, frontierFrom = -1, occupied = 0, maxOccupied = 0;
  const lastPath = [], lastFrontiers = [];
  frames.forEach((f, k) => {
    for (const [id, x, y, z] of f.nodes ?? []) nodes.set(id, [x, y, z]);
    if (f.path) pathFrom = k;
    if (f.frontiers) frontierFrom = k;
    lastPath.push(pathFrom);
    lastFrontiers.push(frontierFrom);
    occupied += f.add.length - f.del.length;
    maxOccupied = Math.max(maxOccupied, occupied);
  });
  return { header: replay, frames, nodes, lastPath, lastFrontiers, maxOccupied,
           duration: frames[frames.length - 1].t };
}

/// Occupied voxels as one instanced mesh: a voxel's slot is swapped with the last on removal,
/// so adding and removing cost O(1) and the mesh draws exactly the occupied count.
class VoxelLayer {
  constructor(header, capacity) {
    const res = header.resolution;
    [this.nx, this.ny, this.nz] = header.grid_size;
    this.origin = header.grid_origin;
    this.res = res;
    const box = new THREE.BoxGeometry(res, res, res);
    const material = new THREE.MeshLambertMaterial();
    this.mesh = new THREE.InstancedMesh(box, material, Math.max(1, capacity));
    this.mesh.count = 0;
    this.mesh.frustumCulled = false;
    this.slotOf = new Map();
    this.voxelAt = [];
    this.matrix = new THREE.Matrix4();
    this.color = new THREE.Color();
    this.mesh.setColorAt(0, this.color);  // allocates the colour buffer
  }

  position(lin) {
    const x = lin % this.nx, y = Math.floor(lin / this.nx) % this.ny;
    const z = Math.floor(lin / (this.nx * this.ny));
    return [this.origin[0] + x * this.res, this.origin[1] + y * this.res,
            this.origin[2] + z * this.res, z];
  }

  add(lin) {
    if (this.slotOf.has(lin)) throw new Error(`voxel ${lin} added twice`);
    const slot = this.mesh.count++;
    const [x, y, z, iz] = this.position(lin);
    this.matrix.makeTranslation(x, y, z);
    this.mesh.setMatrixAt(slot, this.matrix);
    this.color.setHSL(0.66 * (1 - iz / Math.max(1, this.nz - 1)), 0.75, 0.55);  // blue low, red high
    this.mesh.setColorAt(slot, this.color);
    this.slotOf.set(lin, slot);
    this.voxelAt[slot] = lin;
  }

  remove(lin) {
    const slot = this.slotOf.get(lin);
    if (slot === undefined) throw new Error(`voxel ${lin} removed but not present`);
    const last = --this.mesh.count;
    if (slot !== last) {
      const moved = this.voxelAt[last];
      this.mesh.getMatrixAt(last, this.matrix);
      this.mesh.setMatrixAt(slot, this.matrix);
      this.mesh.getColorAt(last, this.color);
      this.mesh.setColorAt(slot, this.color);
      this.slotOf.set(moved, slot);
      this.voxelAt[slot] = moved;
    }
    this.slotOf.delete(lin);
  }

  changed() {
    this.mesh.instanceMatrix.needsUpdate = true;
    this.mesh.instanceColor.needsUpdate = true;
  }
}

/// A polyline or segment set whose points are replaced wholesale.
function lineObject(color, segments) {
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.Float32BufferAttribute([], 3));
  const material = new THREE.LineBasicMaterial({ color });
  return segments ? new THREE.LineSegments(geometry, material) : new THREE.Line(geometry, material);
}

/// Replaces the object's points; the old geometry's buffers are freed on the GPU.
function setPoints(object, flat) {
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.Float32BufferAttribute(flat, 3));
  object.geometry.dispose();
  object.geometry = geometry;
}

class Replay {
  constructor(data, container) {
    this.data = data;
    this.frame = -1;
    this.edges = new Set();  // "a,b" keys of the roadmap at this.frame
    this.roadmapDirty = true;
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(COLORS.background);
    this.scene.add(new THREE.AmbientLight(0xffffff, 1.2));
    const sun = new THREE.DirectionalLight(0xffffff, 1.8);
    sun.position.set(0.4, -0.6, 1.0);
    this.scene.add(sun);
    this.layers = {
      map: new VoxelLayer(data.header, data.maxOccupied),
      flown: lineObject(COLORS.flown, false),
      path: lineObject(COLORS.path, false),
      roadmap: new THREE.Group(),
      frontiers: new THREE.Group(),
      people: new THREE.Group(),
      uav: this.makeUav(),
    };
    this.roadmapLines = lineObject(COLORS.roadmap, true);
    this.roadmapNodes = new THREE.Points(new THREE.BufferGeometry(),
                                         new THREE.PointsMaterial({ color: COLORS.roadmap, size: 4, sizeAttenuation: false }));
    this.layers.roadmap.add(this.roadmapLines, this.roadmapNodes);
    for (const [name, layer] of Object.entries(this.layers))
      this.scene.add(name === 'map' ? layer.mesh : layer);
    this.setupFlown();
    this.drawnPath = this.drawnFrontiers = -1;  // the frames whose path / circles are drawn
    this.ringMaterial = new THREE.MeshBasicMaterial({ color: COLORS.frontier, side: THREE.DoubleSide,
                                                      transparent: true, opacity: 0.55 });
    this.personBox = new THREE.BoxGeometry(1, 1, 1);  // scaled to each person's size
    this.personMaterial = new THREE.MeshLambertMaterial({ color: COLORS.person });
    this.setupView(container);
  }

  /// The flown path: every frame's position, then the UAV's between frames, drawn up to it.
  setupFlown() {
    const frames = this.data.frames;
    this.flown = new Float32Array(3 * (frames.length + 1));
    frames.forEach((f, k) => this.flown.set(f.pose.slice(0, 3), 3 * k));
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(this.flown, 3));
    this.layers.flown.geometry.dispose();
    this.layers.flown.geometry = geometry;
    this.layers.flown.frustumCulled = false;
    this.betweenSlot = -1;  // the slot holding the UAV's position, not its frame's
  }

  makeUav() {
    const g = new THREE.Group();
    g.add(new THREE.Mesh(new THREE.BoxGeometry(0.5, 0.5, 0.2),
                         new THREE.MeshLambertMaterial({ color: COLORS.uav })));
    const nose = new THREE.Mesh(new THREE.ConeGeometry(0.12, 0.5, 12),
                                new THREE.MeshLambertMaterial({ color: COLORS.flown }));
    nose.rotation.z = -Math.PI / 2;  // the cone's axis along +x: the heading
    nose.position.x = 0.45;
    g.add(nose);
    return g;
  }

  setupView(container) {
    this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(window.devicePixelRatio);
    container.appendChild(this.renderer.domElement);
    const [nx, ny, nz] = this.data.header.grid_size;
    const res = this.data.header.resolution, o = this.data.header.grid_origin;
    const centre = new THREE.Vector3(o[0] + nx * res / 2, o[1] + ny * res / 2, o[2] + nz * res / 2);
    const size = Math.max(nx, ny, nz) * res;
    this.camera = new THREE.PerspectiveCamera(45, 1, 0.05, size * 20);
    this.camera.up.set(0, 0, 1);
    this.camera.position.copy(centre).add(new THREE.Vector3(-0.1 * size, -0.65 * size, 0.6 * size));
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.target.copy(centre);
    this.controls.update();
    this.controls.addEventListener('change', () => this.render());
    const resize = () => {
      const w = container.clientWidth, h = container.clientHeight;
      this.renderer.setSize(w, h);
      this.camera.aspect = w / Math.max(1, h);
      this.camera.updateProjectionMatrix();
      this.render();
    };
    new ResizeObserver(resize).observe(container);
    resize();
  }

  apply(f, forward) {
    const voxels = this.layers.map;
    for (const lin of forward ? f.del : f.add) voxels.remove(lin);
    for (const lin of forward ? f.add : f.del) voxels.add(lin);
    const gained = forward ? f.roadmap_add : f.roadmap_del;
    const lost = forward ? f.roadmap_del : f.roadmap_add;
    for (const [a, b] of lost ?? []) this.edges.delete(`${a},${b}`);
    for (const [a, b] of gained ?? []) this.edges.add(`${a},${b}`);
    if (gained || lost) this.roadmapDirty = true;
  }

  /// The state of frame k: frames applied forwards or undone backwards to it.
  seekFrame(k) {
    const frames = this.data.frames;
    k = Math.max(0, Math.min(frames.length - 1, k));
    if (k === this.frame) return;
    while (this.frame < k) this.apply(frames[++this.frame], true);
    while (this.frame > k) this.apply(frames[this.frame--], false);
    this.layers.map.changed();
    this.updateRoadmap();
    this.updateDrawn(k);
  }

  updateRoadmap() {
    if (!this.roadmapDirty) return;
    this.roadmapDirty = false;
    const lines = [], nodes = [];
    for (const key of this.edges) {
      const [a, b] = key.split(',').map(Number);
      if (a === b) nodes.push(...this.data.nodes.get(a));  // the recorder's node marker
      else lines.push(...this.data.nodes.get(a), ...this.data.nodes.get(b));
    }
    setPoints(this.roadmapLines, lines);
    setPoints(this.roadmapNodes, nodes);
  }

  /// The path and the frontier circles as last written by frame k (rebuilt when that changes),
  /// and the people of frame k.
  updateDrawn(k) {
    const frames = this.data.frames;
    const pathFrame = this.data.lastPath[k];
    if (pathFrame !== this.drawnPath) {
      this.drawnPath = pathFrame;
      setPoints(this.layers.path, pathFrame < 0 ? [] : frames[pathFrame].path.flat());
    }
    const frontierFrame = this.data.lastFrontiers[k];
    if (frontierFrame !== this.drawnFrontiers) {
      this.drawnFrontiers = frontierFrame;
      const circles = this.layers.frontiers;
      for (const ring of circles.children) ring.geometry.dispose();
      circles.clear();
      for (const [x, y, z, r] of frontierFrame < 0 ? [] : frames[frontierFrame].frontiers) {
        const ring = new THREE.Mesh(new THREE.RingGeometry(Math.max(0.02, r - 0.06), r + 0.06, 32),
                                    this.ringMaterial);
        ring.position.set(x, y, z);
        circles.add(ring);
      }
    }
    const people = this.layers.people, now = frames[k].people ?? [];
    while (people.children.length < now.length)
      people.add(new THREE.Mesh(this.personBox, this.personMaterial));
    people.children.forEach((body, i) => {
      body.visible = i < now.length;
      if (!body.visible) return;
      const [x, y, z, sx, sy, sz] = now[i];
      body.position.set(x, y, z);
      body.scale.set(sx, sy, sz);
    });
  }

  /// The UAV and the flown path at time t, between the poses of the frames around it.
  placeUav(t) {
    const frames = this.data.frames;
    const k = this.frame;
    const a = frames[k], b = frames[Math.min(k + 1, frames.length - 1)];
    const s = b.t > a.t ? Math.max(0, Math.min(1, (t - a.t) / (b.t - a.t))) : 0;
    const p = a.pose.map((v, i) => v + s * (b.pose[i] - v));
    let dyaw = b.pose[3] - a.pose[3];
    dyaw = Math.atan2(Math.sin(dyaw), Math.cos(dyaw));
    this.layers.uav.position.set(p[0], p[1], p[2]);
    this.layers.uav.rotation.set(0, 0, a.pose[3] + s * dyaw);
    if (this.betweenSlot >= 0 && this.betweenSlot < frames.length)  // its frame's again
      this.flown.set(frames[this.betweenSlot].pose.slice(0, 3), 3 * this.betweenSlot);
    this.betweenSlot = k + 1;
    this.flown.set(p.slice(0, 3), 3 * (k + 1));
    const geometry = this.layers.flown.geometry;
    geometry.attributes.position.needsUpdate = true;
    geometry.setDrawRange(0, k + 2);
  }

  /// Frame of time t: the last frame at or before it.
  frameAt(t) {
    const frames = this.data.frames;
    let lo = 0, hi = frames.length - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (frames[mid].t <= t) lo = mid;
      else hi = mid - 1;
    }
    return lo;
  }

  seek(t) {
    this.time = Math.max(0, Math.min(this.data.duration, t));
    this.seekFrame(this.frameAt(this.time));
    this.placeUav(this.time);
    this.render();
  }

  render() {
    this.renderer.render(this.scene, this.camera);
  }

  /// Pixels of the canvas that are not the background (the tests' "it draws").
  drawnPixels() {
    this.render();
    const gl = this.renderer.getContext();
    const w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
    const px = new Uint8Array(4 * w * h);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
    const bg = COLORS.background;  // sRGB, as the canvas holds it
    const [r0, g0, b0] = [(bg >> 16) & 255, (bg >> 8) & 255, bg & 255];
    let count = 0;
    for (let i = 0; i < px.length; i += 4)
      if (Math.abs(px[i] - r0) + Math.abs(px[i + 1] - g0) + Math.abs(px[i + 2] - b0) > 24) ++count;
    return { drawn: count, total: w * h };
  }
}

function layerToggles(replay) {
  const box = document.getElementById('layers');
  const names = { map: 'map', flown: 'flown', path: 'path', roadmap: 'roadmap',
                  frontiers: 'frontiers', people: 'people', uav: 'UAV' };
  const swatch = { flown: COLORS.flown, path: COLORS.path, roadmap: COLORS.roadmap,
                   frontiers: COLORS.frontier, people: COLORS.person };
  for (const [key, label] of Object.entries(names)) {
    const l = document.createElement('label');
    const input = document.createElement('input');
    input.type = 'checkbox';
    input.checked = true;
    input.id = `layer-${key}`;
    input.addEventListener('change', () => {
      const layer = replay.layers[key];
      (key === 'map' ? layer.mesh : layer).visible = input.checked;
      replay.render();
    });
    l.appendChild(input);
    if (swatch[key] !== undefined) {
      const s = document.createElement('span');
      s.className = 'swatch';
      s.style.background = `#${swatch[key].toString(16).padStart(6, '0')}`;
      l.appendChild(s);
    }
    l.appendChild(document.createTextNode(label));
    box.appendChild(l);
  }
}

function controlsBar(replay, summary) {
  const play = document.getElementById('play'), slider = document.getElementById('time');
  const clock = document.getElementById('clock'), speed = document.getElementById('speed');
  const stats = document.getElementById('stats');
  const res3 = replay.data.header.resolution ** 3;
  slider.max = String(replay.data.duration);
  const show = () => {
    slider.value = String(replay.time);
    clock.textContent = `${replay.time.toFixed(1)} / ${replay.data.duration.toFixed(1)} s`;
    const f = replay.data.frames[replay.frame];
    stats.textContent = `occupied voxels ${replay.layers.map.mesh.count}` +
      ` · known ${(f.known * res3).toFixed(0)} m³` +
      (summary ? ` · final coverage ${(100 * summary.coverage).toFixed(1)} %` : '');
  };
  let playing = false, last = 0;
  const tick = (now) => {
    if (!playing) return;
    const dt = (now - last) / 1000;
    last = now;
    replay.seek(replay.time + dt * Number(speed.value));
    show();
    if (replay.time >= replay.data.duration) {
      playing = false;
      play.textContent = 'Play';
    } else requestAnimationFrame(tick);
  };
  play.addEventListener('click', () => {
    playing = !playing;
    play.textContent = playing ? 'Pause' : 'Play';
    if (playing && replay.time >= replay.data.duration) replay.seek(0);
    last = performance.now();
    if (playing) requestAnimationFrame(tick);
  });
  slider.addEventListener('input', () => {
    replay.seek(Number(slider.value));
    show();
  });
  play.disabled = slider.disabled = false;
  return show;
}

async function fetchJson(url, required) {
  const response = await fetch(url);
  if (response.ok) return response.json();
  if (required) throw new Error(`${url}: HTTP ${response.status}`);
  return null;
}

async function main() {
  const title = document.getElementById('title');
  const data = decode(await fetchJson('/episode/replay.json', true));
  const summary = await fetchJson('/episode/summary.json', false);
  const h = data.header;
  title.textContent = `${h.world} · ${h.planner} · seed ${h.seed}`;
  const replay = new Replay(data, document.getElementById('view'));
  replay.seek(0);
  layerToggles(replay);
  const show = controlsBar(replay, summary);
  show();
  window.hireReplay = {
    duration: data.duration,
    frames: data.frames.length,
    seek: (t) => { replay.seek(t); show(); },
    occupiedVoxels: () => replay.layers.map.mesh.count,
    drawnPixels: () => replay.drawnPixels(),
    ready: true,
  };
}

main().catch((e) => {
  document.getElementById('title').textContent = `cannot play this replay: ${e.message}`;
  console.error(e);
});
