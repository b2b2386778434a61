// The page of `slender view` (docs/viewer.md): draws what the server computes — the arm's disks,
// backbone and cables, the scene, a plan's steps — and asks the server for every solve. No physics
// here: the shapes, tensions and clearances all come from the JSON API (or, in the mission's
// index.html, from the data embedded in the page by the same API).
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

const embedded = window.SLENDER_DATA || null;
const $ = (id) => document.getElementById(id);

async function get(path) {
  const r = await fetch(path);
  return { status: r.status, body: await r.json() };
}
async function post(path, body) {
  const r = await fetch(path, { method: 'POST', headers: { 'Content-Type': 'application/json' }, body: JSON.stringify(body) });
  return { status: r.status, body: await r.json() };
}

// ---- three.js set-up ----
const view = $('view');
const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(1);
renderer.setClearColor(0xffffff, 1);
view.appendChild(renderer.domElement);
const scene3 = new THREE.Scene();
const camera = new THREE.PerspectiveCamera(35, 1, 0.001, 20);
camera.up.set(0, 0, 1);
const controls = new OrbitControls(camera, renderer.domElement);
controls.addEventListener('change', () => render());
scene3.add(new THREE.AmbientLight(0xffffff, 0.9));
const sun = new THREE.DirectionalLight(0xffffff, 1.6);
sun.position.set(1, -2, 3);
scene3.add(sun);
const sceneGroup = new THREE.Group();
const armGroup = new THREE.Group();
const pathGroup = new THREE.Group();
scene3.add(sceneGroup, armGroup, pathGroup);

function resize() {
  const w = view.clientWidth, h = view.clientHeight;
  renderer.setSize(w, h);
  camera.aspect = w / h;
  camera.updateProjectionMatrix();
  render();
}
function render() { renderer.render(scene3, camera); }
window.addEventListener('resize', resize);

const v3 = (a) => new THREE.Vector3(a[0], a[1], a[2]);

// A frame {position_m, rotation (rows)} as a Matrix4.
function matrixOf(f) {
  const R = f.rotation, p = f.position_m;
  return new THREE.Matrix4().set(R[0][0], R[0][1], R[0][2], p[0], R[1][0], R[1][1], R[1][2], p[1],
                                 R[2][0], R[2][1], R[2][2], p[2], 0, 0, 0, 1);
}

// A cylinder of radius r from a to b.
function cylinder(a, b, r, material, open = false) {
  const d = new THREE.Vector3().subVectors(b, a);
  const g = new THREE.CylinderGeometry(r, r, d.length(), 48, 1, open);
  const m = new THREE.Mesh(g, material);
  m.position.copy(a).addScaledVector(d, 0.5);
  m.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), d.clone().normalize());
  return m;
}

// ---- the scene: liners, port, feed tube ----
let sceneData = null;
const feedTubeMaterial = new THREE.MeshStandardMaterial({ color: 0x8d6e63 });
let feedTube = null;
function drawScene(s) {
  sceneData = s;
  sceneGroup.clear();
  const c = s.combustor, axis = v3(c.axis_direction).normalize(), centre = v3(c.axis_point_m);
  const a = centre.clone().addScaledVector(axis, -c.axial_depth_m / 2), b = centre.clone().addScaledVector(axis, c.axial_depth_m / 2);
  const liner = (r, color) => cylinder(a, b, r, new THREE.MeshStandardMaterial({ color, transparent: true, opacity: 0.12,
    side: THREE.DoubleSide, depthWrite: false }), true);
  sceneGroup.add(liner(c.outer_radius_m, 0x1565c0), liner(c.inner_radius_m, 0x2e7d32));
  const port = s.port;
  sceneGroup.add(cylinder(v3(port.entry_m), v3(port.inner_end_m), port.diameter_m / 2,
    new THREE.MeshStandardMaterial({ color: 0x9e9e9e, transparent: true, opacity: 0.35, side: THREE.DoubleSide, depthWrite: false }), true));
  drawPatch(s.repair_patch);
  for (const o of s.obstacles || []) drawObstacle(o, c);
}

// The repair patch on the outer liner: the server's grid of surface points (row-major, axial outer)
// as a mesh, its edge through the corners, and the reach map's grid points as dots.
let patchObject = null;
function drawPatch(p) {
  patchObject = null;
  if (!p || !p.placed) return;
  const n = p.surface_points_per_side, pts = p.surface_m;
  const position = new Float32Array(pts.flat()), index = [];
  for (let i = 0; i + 1 < n; ++i) {
    for (let j = 0; j + 1 < n; ++j) {
      const a = i * n + j, b = a + 1, c = a + n, d = c + 1;
      index.push(a, b, d, a, d, c);
    }
  }
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.BufferAttribute(position, 3));
  g.setIndex(index);
  g.computeVertexNormals();
  const group = new THREE.Group();
  group.add(new THREE.Mesh(g, new THREE.MeshStandardMaterial({ color: 0xff8f00, side: THREE.DoubleSide, transparent: true,
    opacity: 0.75, depthWrite: false })));
  const edge = [0, n - 1, n * n - 1, n * (n - 1)].map((k) => v3(pts[k]));
  const borderPoints = [];
  for (let j = 0; j < n; ++j) borderPoints.push(v3(pts[j]));
  for (let i = 1; i < n; ++i) borderPoints.push(v3(pts[i * n + n - 1]));
  for (let j = n - 2; j >= 0; --j) borderPoints.push(v3(pts[(n - 1) * n + j]));
  for (let i = n - 2; i >= 0; --i) borderPoints.push(v3(pts[i * n]));
  group.add(new THREE.Line(new THREE.BufferGeometry().setFromPoints(borderPoints),
    new THREE.LineBasicMaterial({ color: 0xe65100 })));
  const dot = new THREE.SphereGeometry(Math.max(p.size_m / 80, 0.0003), 10, 8);
  const dotMaterial = new THREE.MeshBasicMaterial({ color: 0x4e342e });
  for (const q of p.points_m) {
    const m = new THREE.Mesh(dot, dotMaterial);
    m.position.copy(v3(q));
    group.add(m);
  }
  group.userData = { corners: edge, centre: v3(p.centre_m), tool: v3(p.work_site.tool_m) };
  patchObject = group;
  sceneGroup.add(group);
}

// An obstacle as the scene defines it: a cylinder between its two points, a box at its centre
// and rotation, a plane as a square across the annulus through its point, square to its normal.
const obstacleMaterial = new THREE.MeshStandardMaterial({ color: 0x6d4c41, transparent: true, opacity: 0.6, side: THREE.DoubleSide });
function drawObstacle(o, combustor) {
  let m = null;
  if (o.kind === 'cylinder') {
    m = cylinder(v3(o.point_m), v3(o.point2_m), o.radius_m, obstacleMaterial);
  } else if (o.kind === 'box') {
    const h = o.half_extents_m;
    m = new THREE.Mesh(new THREE.BoxGeometry(2 * h[0], 2 * h[1], 2 * h[2]), obstacleMaterial);
    m.applyMatrix4(matrixOf({ rotation: o.rotation, position_m: o.point_m }));
  } else if (o.kind === 'plane') {
    const side = 2 * combustor.outer_radius_m;
    m = new THREE.Mesh(new THREE.PlaneGeometry(side, side), obstacleMaterial);
    m.quaternion.setFromUnitVectors(new THREE.Vector3(0, 0, 1), v3(o.normal).normalize());
    m.position.copy(v3(o.point_m));
  }
  if (m) {
    m.name = `obstacle ${o.name}`;
    sceneGroup.add(m);
  }
}
// The feed tube from the arm's base disk back out through the port.
function drawFeedTube(base) {
  if (!sceneData) return;
  if (feedTube) sceneGroup.remove(feedTube);
  const dir = v3(sceneData.port.direction).normalize();
  const out = v3(sceneData.port.entry_m).addScaledVector(dir, -0.06);
  feedTube = cylinder(out, base, sceneData.feed_tube.diameter_m / 2, feedTubeMaterial);
  sceneGroup.add(feedTube);
}

// ---- the arm ----
let rated = {};  // cable name → rated load [N]
function tensionColor(t, r) {
  if (!(r > 0)) return new THREE.Color(0x888888);
  if (t > r) return new THREE.Color(0xff0000);
  return new THREE.Color().setHSL(0.66 * (1 - Math.min(t / r, 1)) ** 1, 0.9, 0.45);
}
const diskGeometry = new THREE.CylinderGeometry(1, 1, 1, 32);
const turn = new THREE.Matrix4().makeRotationX(Math.PI / 2);
let hoverables = [];
let lastDisks = [];
let lastShape = null;

// One arm: its disks (coloured `diskColor`), backbone and cables (by `tensions`: name → N).
function armObject(shape, tensions, diskColor, opacity = 1) {
  const g = new THREE.Group();
  const mat = new THREE.MeshStandardMaterial({ color: diskColor, transparent: opacity < 1, opacity });
  for (const d of shape.disks) {
    const m = new THREE.Mesh(diskGeometry, mat);
    m.matrixAutoUpdate = false;
    m.matrix.copy(matrixOf(d)).multiply(turn).multiply(new THREE.Matrix4().makeScale(d.radius_m, 0.0015, d.radius_m));
    g.add(m);
  }
  const spine = shape.disks.map((d) => v3(d.position_m));
  g.add(new THREE.Line(new THREE.BufferGeometry().setFromPoints(spine), new THREE.LineBasicMaterial({ color: 0x222222 })));
  for (const c of shape.cables) {
    const t = tensions ? tensions[c.name] : undefined;
    const color = t === undefined ? new THREE.Color(0x999999) : tensionColor(t, rated[c.name]);
    const line = new THREE.Line(new THREE.BufferGeometry().setFromPoints(c.points_m.map(v3)),
      new THREE.LineBasicMaterial({ color, transparent: opacity < 1, opacity }));
    line.userData = { cable: c.name, section: c.section, tension: t };
    g.add(line);
    if (opacity === 1) hoverables.push(line);
  }
  return g;
}

function showArms(arms) {
  armGroup.clear();
  hoverables = [];
  for (const a of arms) armGroup.add(armObject(a.shape, a.tensions, a.color, a.opacity));
  lastDisks = arms[0].shape.disks.map((d) => v3(d.position_m));
  lastShape = arms[0].shape;
  drawFeedTube(lastDisks[0]);
  render();
}

function fitCamera(points) {
  const box = new THREE.Box3().setFromPoints(points);
  const centre = box.getCenter(new THREE.Vector3()), size = box.getSize(new THREE.Vector3()).length();
  controls.target.copy(centre);
  // From the engine's front, a little to the side and above: the C lies in W's Y–Z plane.
  camera.position.copy(centre).add(new THREE.Vector3(size * 1.5, -size * 0.45, size * 0.35));
  camera.near = size / 100;
  camera.far = size * 20;
  camera.updateProjectionMatrix();
  controls.update();
  render();
}

// ---- hover: a cable's name and tension ----
const ray = new THREE.Raycaster();
renderer.domElement.addEventListener('mousemove', (e) => {
  const rect = renderer.domElement.getBoundingClientRect();
  const p = new THREE.Vector2(((e.clientX - rect.left) / rect.width) * 2 - 1, -((e.clientY - rect.top) / rect.height) * 2 + 1);
  ray.params.Line.threshold = 0.0015;
  ray.setFromCamera(p, camera);
  const hit = ray.intersectObjects(hoverables, false)[0];
  const tip = $('tip');
  if (!hit) { tip.style.display = 'none'; return; }
  const u = hit.object.userData;
  tip.textContent = `cable ${u.cable} (section ${u.section}): ` +
    (u.tension === undefined ? 'no tension' : `${u.tension.toFixed(3)} N of ${rated[u.cable]} N rated`);
  tip.style.left = `${e.clientX - rect.left + 12}px`;
  tip.style.top = `${e.clientY - rect.top + 12}px`;
  tip.style.display = 'block';
});

// ---- the tension table and the status ----
function showTensions(cables) {
  $('tensions-box').style.display = '';
  const body = $('tensions').querySelector('tbody');
  body.innerHTML = '';
  for (const c of cables) {
    const name = c.name ?? c.cable, t = c.tension_n, r = rated[name];
    const tr = document.createElement('tr');
    tr.dataset.cable = name;
    if (t > r) tr.className = 'over';
    tr.innerHTML = `<td>${name}</td><td>${c.section ?? ''}</td><td class="tension" data-value="${t}">${t.toFixed(3)}</td><td>${r}</td>`;
    body.appendChild(tr);
  }
}
function setStatus(text, bad) {
  const s = $('status');
  s.textContent = text;
  s.className = bad ? 'bad' : '';
}

// ---- live statics: a slider per section ----
let robot = null;
const configuration = [];  // per section {theta, phi} [deg]
let inFlight = false, queued = false, requests = 0;
let idleWaiters = [];
function sectionsDeg() { return configuration.map((c, i) => (robot.sections[i].dof === 2 ? [c.theta, c.phi] : c.theta)); }

async function solve() {
  if (inFlight) { queued = true; return; }
  inFlight = true;
  const request = { sections_deg: sectionsDeg(), payload_g: Number($('payload').value) || 0 };
  const r = await post('/api/statics/inverse', request);
  requests += 1;
  if (r.status !== 200) {
    setStatus(`${r.body.field}: ${r.body.error}`, true);
  } else {
    const st = r.body.statics, tensions = {};
    for (const c of st.cables) tensions[c.name] = c.tension_n;
    showTensions(st.cables);
    const over = r.body.over_rated_load;
    if (!st.converged || st.status !== 'converged') setStatus(r.body.message || st.message, true);
    else if (over.length) setStatus(`over the rated load: ${over.join(', ')}`, true);
    else setStatus(`converged in ${st.iterations} iterations, residual ${st.residual_nm.toExponential(1)} N·m`, false);
    showArms([{ shape: r.body.shape, tensions, color: 0x455a64 }]);
  }
  inFlight = false;
  if (queued) { queued = false; return solve(); }
  const w = idleWaiters; idleWaiters = []; w.forEach((f) => f());
}

function slider(label, id, lo, hi, value, onChange) {
  const row = document.createElement('div');
  row.className = 'row';
  row.innerHTML = `<label for="${id}">${label}</label><input type="range" id="${id}" min="${lo}" max="${hi}" step="0.1" value="${value}">` +
    `<input type="number" id="${id}-value" min="${lo}" max="${hi}" step="0.1" value="${value}">`;
  const range = row.querySelector('input[type=range]'), number = row.querySelector('input[type=number]');
  range.addEventListener('input', () => { number.value = range.value; onChange(Number(range.value)); });
  // A typed value is sent as typed, also beyond the bounds: the server says why it is refused.
  number.addEventListener('change', () => { range.value = number.value; onChange(Number(number.value)); });
  return row;
}

function buildSliders() {
  const box = $('sliders');
  box.innerHTML = '';
  robot.sections.forEach((s, i) => {
    configuration.push({ theta: 0, phi: 0 });
    const lo = s.theta_min_deg ?? -180, hi = s.theta_max_deg ?? 180;
    box.appendChild(slider(`θ${s.section}`, `theta-${s.section}`, lo.toFixed(1), hi.toFixed(1), 0, (v) => { configuration[i].theta = v; solve(); }));
    if (s.dof === 2) box.appendChild(slider(`φ${s.section}`, `phi-${s.section}`, 0, 360, 0, (v) => { configuration[i].phi = v; solve(); }));
  });
}
function setConfiguration(sections) {
  sections.forEach((v, i) => {
    const [theta, phi] = Array.isArray(v) ? v : [v, 0];
    configuration[i] = { theta, phi };
    const s = robot.sections[i].section;
    for (const [id, x] of [[`theta-${s}`, theta], [`phi-${s}`, phi]]) {
      if (!$(id)) continue;
      $(id).value = x;
      $(`${id}-value`).value = Number(x.toFixed(4));
    }
  });
  return solve();
}

// ---- playback of a plan ----
let plan = null, playing = null, playbackDone = false;
function clearanceColor(c) {
  if (c === undefined) return 0x455a64;
  return c < 0 ? 0xd50000 : c < 0.003 ? 0xff9800 : 0x2e7d32;
}
function showStep(i) {
  const s = plan.steps[i];
  $('step').value = i;
  const cl = s.clearance ? s.clearance.clearance_m : undefined;
  $('step-label').textContent = `step ${s.step}, feed ${(1000 * s.feed_m).toFixed(1)} mm` +
    (cl === undefined ? '' : `, clearance ${(1000 * cl).toFixed(1)} mm (${s.clearance.surface})`);
  const tensions = {};
  if (s.cables) for (const c of s.cables) tensions[c.cable] = c.tension_n;
  const arms = [{ shape: s.planned, tensions: s.cables ? tensions : undefined, color: clearanceColor(cl) }];
  if (s.loaded && $('show-loaded').checked) arms.push({ shape: s.loaded, tensions: undefined, color: 0xef6c00, opacity: 0.45 });
  if (s.cables) showTensions(s.cables.map((c) => ({ ...c, section: '' })));
  $('tensions-box').style.display = s.cables ? '' : 'none';
  showArms(arms);
  // A small clearance marked: a sphere on the disk nearest the scene, the colour of its clearance.
  if (cl !== undefined && cl < 0.003 && s.clearance.disk >= 0 && s.clearance.disk < s.planned.disks.length) {
    const m = new THREE.Mesh(new THREE.SphereGeometry(0.006, 16, 12),
      new THREE.MeshBasicMaterial({ color: clearanceColor(cl), transparent: true, opacity: 0.5, depthWrite: false }));
    m.position.copy(v3(s.planned.disks[s.clearance.disk].position_m));
    armGroup.add(m);
    render();
  }
  if (cl !== undefined) setStatus(cl < 0 ? `step ${s.step}: collision with the ${s.clearance.surface}` :
    `step ${s.step}: clear of the scene by ${(1000 * cl).toFixed(1)} mm`, cl < 0);
}
function loadPlan(p) {
  plan = p;
  playbackDone = false;
  $('playback').style.display = p.steps.length ? '' : 'none';
  if (!p.steps.length) return;
  $('step').max = p.steps.length - 1;
  // A closed-loop log (control insert --out DIR/closed-loop-steps.json) plays the loop's arm.
  $('playback').querySelector('h2').textContent =
    p.motion === 'closed-loop insertion' ? 'Closed loop: the arm as the loop left it' : 'Plan';
  // The path the tool followed, and the arm at its last step framed.
  pathGroup.clear();
  const tips = p.steps.map((s) => v3(s.planned.tool.position_m));
  const path = new THREE.Line(new THREE.BufferGeometry().setFromPoints(tips),
    new THREE.LineDashedMaterial({ color: 0x6a1b9a, dashSize: 0.004, gapSize: 0.003 }));
  path.computeLineDistances();
  pathGroup.add(path);
  const last = p.steps[p.steps.length - 1].planned.disks.map((d) => v3(d.position_m));
  fitCamera(last.concat(tips));
  // The report opens at full insertion; the live page at the plan's start, ready to play.
  showStep(embedded ? p.steps.length - 1 : 0);
}
function play() {
  if (!plan || !plan.steps.length) return;
  if (playing) { clearInterval(playing); playing = null; return; }
  playbackDone = false;
  let i = Number($('step').value);
  if (i >= plan.steps.length - 1) i = 0;
  playing = setInterval(() => {
    showStep(i);
    if (i >= plan.steps.length - 1) { clearInterval(playing); playing = null; playbackDone = true; return; }
    i += Math.max(1, Math.round(plan.steps.length / 150));
    if (i > plan.steps.length - 1) i = plan.steps.length - 1;
  }, 30);
}
$('play').addEventListener('click', play);
$('step').addEventListener('input', () => showStep(Number($('step').value)));
$('show-loaded').addEventListener('change', () => plan && showStep(Number($('step').value)));
$('plan-file').addEventListener('change', async (e) => {
  const file = e.target.files[0];
  if (!file) return;
  let doc;
  try { doc = JSON.parse(await file.text()); } catch (err) { setStatus(`${file.name}: not JSON`, true); return; }
  const r = await post('/api/plan', doc);
  if (r.status !== 200) setStatus(`${r.body.field}: ${r.body.error}`, true);
  else loadPlan(r.body);
});

// ---- legend ----
$('legend').innerHTML = 'cables: <span style="color:#1e40c8">■</span> pretension … <span style="color:#d22">■</span> rated load; ' +
  'arm in a plan: <span style="color:#2e7d32">■</span> clear <span style="color:#ff9800">■</span> &lt; 3 mm <span style="color:#d50000">■</span> collision';

// ---- start ----
async function start() {
  resize();
  robot = embedded ? embedded.robot : (await get('/api/robot')).body;
  for (const c of robot.cables) rated[c.name] = c.rated_load_n;
  drawScene(embedded ? embedded.scene : (await get('/api/scene')).body);
  if (embedded) {
    $('live').style.display = 'none';
    $('plan-load').style.display = 'none';
    $('mode').textContent = 'The plan of this report, embedded (no server: no live statics).';
  } else {
    buildSliders();
    $('straight').addEventListener('click', () => setConfiguration(robot.sections.map(() => [0, 0]).map((v, i) => (robot.sections[i].dof === 2 ? v : 0))));
    $('cc').addEventListener('click', () => setConfiguration(robot.cc_sections_deg.map((v, i) => (robot.sections[i].dof === 2 ? v : v[0]))));
    $('cc').disabled = !robot.cc_sections_deg;
    $('payload').addEventListener('change', () => solve());
  }
  fitCamera(robot.straight.disks.map((d) => v3(d.position_m)));
  showArms([{ shape: robot.straight, tensions: undefined, color: 0x455a64 }]);
  const p = embedded ? embedded.plan : (await get('/api/plan')).body;
  if (p && p.steps && p.steps.length) loadPlan(p);
  else $('playback').style.display = embedded ? 'none' : '';
  if (!embedded) await solve();
  else if (!plan) setStatus('no plan in this report', true);
  window.slenderViewer.ready = true;
}

function toPage(point) {
  const p = point.clone().project(camera), rect = renderer.domElement.getBoundingClientRect();
  return { x: rect.left + (p.x + 1) / 2 * rect.width, y: rect.top + (1 - p.y) / 2 * rect.height };
}

// For the end-to-end test (tests/viewer) and the screenshots: where a disk is on the screen, and
// whether the page is done with its requests and its playback.
window.slenderViewer = {
  ready: false,
  idle: () => (inFlight ? new Promise((f) => idleWaiters.push(f)) : Promise.resolve()),
  requests: () => requests,
  setConfiguration,
  play,
  playbackDone: () => playbackDone,
  diskCount: () => lastDisks.length,
  fit: () => fitCamera(lastDisks),
  // A disk's centre in CSS pixels of the page.
  project(i) { return toPage(lastDisks[i]); },
  // The repair patch's centre in CSS pixels, or null when it is not drawn.
  projectPatch() { return patchObject ? toPage(patchObject.userData.centre) : null; },
  // Frame the camera on the repair patch and the tool at the work site (for the screenshot and the test).
  fitPatch() {
    const u = patchObject && patchObject.userData;
    if (u) fitCamera([...u.corners, u.centre, u.tool]);
  },
  // The middle point of a cable's polyline in CSS pixels (to hover over it).
  projectCable(name) {
    const c = lastShape.cables.find((x) => x.name === name);
    return toPage(v3(c.points_m[Math.floor(c.points_m.length / 2)]));
  },
};
start();
