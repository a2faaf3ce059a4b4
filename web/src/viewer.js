// The page of `unpile view`: the pile in 3D (three.js), coloured by removal cost,
// with contact regions, support arrows, the plan as a slider and the scene's
// cloud. The data is the JSON that the CLI writes into #unpile-data; positions
// are in unpile's frame (metres, z up).
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

const data = JSON.parse(document.getElementById('unpile-data').textContent);
const container = document.getElementById('view');

const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio);
renderer.setSize(container.clientWidth, container.clientHeight);
container.appendChild(renderer.domElement);

const scene = new THREE.Scene();
scene.background = new THREE.Color('#f4f4f4');
scene.add(new THREE.AmbientLight(0xffffff, 1.6));
const sun = new THREE.DirectionalLight(0xffffff, 1.4);
sun.position.set(0.4, -0.6, 1.0);
scene.add(sun);

const camera = new THREE.PerspectiveCamera(40, container.clientWidth / container.clientHeight, 0.01, 1000);
camera.up.set(0, 0, 1);
const controls = new OrbitControls(camera, renderer.domElement);
controls.addEventListener('change', render);

// One mesh per object, built from its convex parts (faces are convex polygons: fans).
function objectGeometry(object) {
  const positions = [];
  for (const part of object.parts)
    for (const face of part.faces)
      for (let k = 1; k + 1 < face.length; ++k)
        for (const v of [face[0], face[k], face[k + 1]]) positions.push(...part.vertices[v]);
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.Float32BufferAttribute(positions, 3));
  geometry.computeVertexNormals();
  return geometry;
}

const meshes = new Map();  // id -> mesh
const pickable = [];
const staticGroup = new THREE.Group();
scene.add(staticGroup);
const bounds = new THREE.Box3();
for (const object of data.objects) {
  const faded = object.static;
  const material = new THREE.MeshLambertMaterial({
    color: object.colour, transparent: faded, opacity: faded ? 0.18 : 1, depthWrite: !faded,
    side: faded ? THREE.DoubleSide : THREE.FrontSide, flatShading: true,
  });
  const mesh = new THREE.Mesh(objectGeometry(object), material);
  const edges = new THREE.LineSegments(new THREE.EdgesGeometry(mesh.geometry, 20),
    new THREE.LineBasicMaterial({ color: faded ? '#999999' : '#333333', transparent: faded, opacity: faded ? 0.4 : 1 }));
  mesh.add(edges);
  if (object.class === 'cannot_stand' || object.class === 'undetermined') {
    // Marked beyond colour: a wire cage around what the analysis cannot answer for.
    const cage = new THREE.BoxHelper(mesh, object.class === 'cannot_stand' ? '#5b2a86' : '#444444');
    mesh.add(cage);
  }
  mesh.userData.object = object;
  meshes.set(object.id, mesh);
  (faded ? staticGroup : scene).add(mesh);
  if (!faded) pickable.push(mesh);
  if (!object.static) bounds.expandByObject(mesh);  // the camera frames the pile
}
if (bounds.isEmpty()) for (const mesh of meshes.values()) bounds.expandByObject(mesh);
if (bounds.isEmpty()) bounds.set(new THREE.Vector3(-1, -1, -1), new THREE.Vector3(1, 1, 1));

const centreOf = (id) => new THREE.Vector3(...data.objects.find((o) => o.id === id).centre);

// Contact regions: polygon, segment or point, drawn as an outline with dots at its vertices.
const contactGroup = new THREE.Group();
scene.add(contactGroup);
const contactMaterial = new THREE.LineBasicMaterial({ color: '#1f3fbf', depthTest: false });
const contactDots = new THREE.PointsMaterial({ color: '#1f3fbf', size: 5, sizeAttenuation: false, depthTest: false });
for (const contact of data.contacts) {
  const points = contact.points.map((p) => new THREE.Vector3(...p));
  const geometry = new THREE.BufferGeometry().setFromPoints(points);
  const region = new THREE.Group();
  region.add(points.length > 2 ? new THREE.LineLoop(geometry, contactMaterial)
                               : new THREE.Line(geometry, contactMaterial));
  region.add(new THREE.Points(geometry, contactDots));
  region.userData.ends = [contact.a, contact.b];
  contactGroup.add(region);
}
contactGroup.renderOrder = 2;  // a group's order holds for all it contains: after the objects

// Direct support relations as arrows from the supporter's centre to the supported one's;
// from a static supporter (a floor, a wall), from the middle of their contact instead.
const supportGroup = new THREE.Group();
scene.add(supportGroup);
const isStatic = new Set(data.objects.filter((o) => o.static).map((o) => o.id));
function contactMiddle(a, b) {
  const contact = data.contacts.find((c) => (c.a === a && c.b === b) || (c.a === b && c.b === a));
  if (!contact || contact.points.length === 0) return null;
  return contact.points.reduce((sum, p) => sum.add(new THREE.Vector3(...p)), new THREE.Vector3())
    .divideScalar(contact.points.length);
}
for (const arrow of data.support) {
  const to = centreOf(arrow.supported);
  const from = (isStatic.has(arrow.supporter) && contactMiddle(arrow.supporter, arrow.supported)) ||
               centreOf(arrow.supporter);
  const length = from.distanceTo(to);
  if (length === 0) continue;
  const helper = new THREE.ArrowHelper(to.clone().sub(from).normalize(), from, length, '#000000',
                                       Math.min(0.25 * length, 0.12), Math.min(0.12 * length, 0.06));
  helper.traverse((child) => {  // drawn over the objects they join
    if (child.material) child.material.depthTest = false;
    child.renderOrder = 3;
  });
  helper.userData.ends = [arrow.supporter, arrow.supported];
  supportGroup.add(helper);
}

// The scene's point cloud over the objects.
let cloud = null;
if (data.cloud.length > 0) {
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.Float32BufferAttribute(data.cloud, 3));
  cloud = new THREE.Points(geometry, new THREE.PointsMaterial({ color: '#00a0c0', size: 2, sizeAttenuation: false }));
  scene.add(cloud);
} else {
  document.getElementById('cloud-toggle').style.display = 'none';
}

// Camera: in front of the pile (the container door is at x = 0), a little above.
const centre = bounds.getCenter(new THREE.Vector3());
const radius = Math.max(bounds.getSize(new THREE.Vector3()).length() / 2, 0.1);
const distance = 1.15 * radius / Math.sin(THREE.MathUtils.degToRad(camera.fov / 2));  // the bounding sphere fits
camera.position.copy(centre).add(new THREE.Vector3(-1.6, -2.2, 1.3).normalize().multiplyScalar(distance));
camera.near = radius / 100;
camera.far = radius * 100;
camera.updateProjectionMatrix();
controls.target.copy(centre);
controls.update();

// Plan slider: step k shows the pile after the first k removals.
const slider = document.getElementById('plan');
const stepLabel = document.getElementById('step');
slider.max = String(data.plan.length);
if (data.plan.length === 0) document.getElementById('plan-controls').style.display = 'none';
function showStep(k) {
  const removed = new Set(data.plan.slice(0, k).map((s) => s.remove));
  for (const [id, mesh] of meshes) mesh.visible = !removed.has(id);
  for (const shown of [...supportGroup.children, ...contactGroup.children])
    shown.visible = !shown.userData.ends.some((id) => removed.has(id));
  const step = data.plan[k - 1];
  stepLabel.textContent = k === 0 ? `before step 1 of ${data.plan.length}`
    : `step ${k}: remove ${step.remove}` + (step.hold ? ` (hold ${step.hold})` : '');
  render();
}
slider.addEventListener('input', () => showStep(Number(slider.value)));

for (const [box, group] of [['show-contacts', contactGroup], ['show-support', supportGroup],
                            ['show-static', staticGroup], ['show-cloud', cloud]]) {
  const input = document.getElementById(box);
  if (group) input.addEventListener('change', () => { group.visible = input.checked; render(); });
}

// Click an object: its id, shape, cost, and the support relations it is in.
const panel = document.getElementById('panel');
function describe(object) {
  const list = (ids) => (ids.length ? ids.join(', ') : '–');
  const cost = object.class === 'determined' ? String(object.cost)
    : object.class === 'cannot_stand' ? 'cannot stand as given'
    : object.class === 'undetermined' ? `undetermined (cost ${object.cost})` : object.class === 'static' ? 'static' : 'no report';
  const rows = [['id', object.id], ['shape', object.shape], ['cost', cost],
                ['supports', list(object.supports)], ['supported by', list(object.supported_by)]];
  panel.replaceChildren(...rows.map(([name, value]) => {
    const row = document.createElement('div');
    const key = document.createElement('b');
    key.textContent = name + ': ';
    row.append(key, value);
    return row;
  }));
}
const pointer = new THREE.Vector2();
const raycaster = new THREE.Raycaster();
let pressed = null;
renderer.domElement.addEventListener('pointerdown', (e) => { pressed = [e.clientX, e.clientY]; });
renderer.domElement.addEventListener('pointerup', (e) => {
  if (!pressed || Math.hypot(e.clientX - pressed[0], e.clientY - pressed[1]) > 4) return;  // a drag orbits
  const rect = renderer.domElement.getBoundingClientRect();
  pointer.set(((e.clientX - rect.left) / rect.width) * 2 - 1, -((e.clientY - rect.top) / rect.height) * 2 + 1);
  raycaster.setFromCamera(pointer, camera);
  const hit = raycaster.intersectObjects(pickable.filter((m) => m.visible), false)[0];
  if (hit) describe(hit.object.userData.object);
  else panel.replaceChildren();
});

document.getElementById('title').textContent = data.title;  // the scene's file name
document.getElementById('legend').replaceChildren(...data.legend.flatMap((entry) => {
  const swatch = document.createElement('span');
  swatch.style.background = entry.colour;
  return [swatch, entry.text];
}));

function render() { renderer.render(scene, camera); }
window.addEventListener('resize', () => {
  camera.aspect = container.clientWidth / container.clientHeight;
  camera.updateProjectionMatrix();
  renderer.setSize(container.clientWidth, container.clientHeight);
  render();
});
showStep(0);

// For tests and scripts, in CSS pixels of the page: where an object's centre is
// drawn, and a point where the object itself is seen (the CPU ray caster's answer,
// not the GPU's): the pixel seen on it nearest the middle of all those seen on it.
function toScreen(p) {
  const q = p.clone().project(camera), rect = renderer.domElement.getBoundingClientRect();
  return [rect.left + (q.x + 1) / 2 * rect.width, rect.top + (1 - q.y) / 2 * rect.height];
}
function visiblePoint(id) {
  const mesh = meshes.get(id), rect = renderer.domElement.getBoundingClientRect();
  const seen = [];
  for (let y = 2; y < rect.height; y += 4)
    for (let x = 2; x < rect.width; x += 4) {
      pointer.set((x / rect.width) * 2 - 1, -(y / rect.height) * 2 + 1);
      raycaster.setFromCamera(pointer, camera);
      const hit = raycaster.intersectObjects(pickable.filter((m) => m.visible), false)[0];
      if (hit && hit.object === mesh) seen.push([rect.left + x, rect.top + y]);
    }
  if (seen.length === 0) return null;
  const mid = seen.reduce(([a, b], [x, y]) => [a + x / seen.length, b + y / seen.length], [0, 0]);
  return seen.reduce((best, p) => (Math.hypot(p[0] - mid[0], p[1] - mid[1]) <
                                   Math.hypot(best[0] - mid[0], best[1] - mid[1]) ? p : best));
}
window.unpileView = { project: (id) => toScreen(centreOf(id)), visiblePoint, ready: true };
