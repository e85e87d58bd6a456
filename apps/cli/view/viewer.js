// capkit's viewer page (apps/cli/view/viewer_page.hpp): draws the scene of #capkit-scene
// (viewer_scene.hpp) with three.js (the global THREE, inlined before this script): the arms, every
// capacity set at the hand (translucent faces, edges, vertices with their coordinates on hover),
// a toggle and a legend entry for each, orbit / pan / zoom (OrbitControls), and the words.
// A motion scene (scene.frames) also gets a time slider, play / pause and a plot of one column.
//
// window.capkitView is the page's interface for tests and scripts: ready, scene, render(),
// setVisible(name, on), visible(name), orbit(azimuth, polar) [rad], project(p) -> {x, y} (CSS px
// in the page), hand() -> the hand [m], vertexText(name, k), showVertex(name, k), setFrame(k),
// frame(), play(on).
(function () {
  'use strict';
  const scene = JSON.parse(document.getElementById('capkit-scene').textContent);
  const view = document.getElementById('capkit-view');
  const side = document.getElementById('capkit-side');
  const tip = document.getElementById('capkit-tip');
  const timeline = document.getElementById('capkit-timeline');
  const frames = scene.frames || null;  // a motion: [{time, anchor, arms, sets: {name: geometry}}]
  if (frames) timeline.style.display = 'block', view.style.bottom = '150px';

  const v3 = (p) => new THREE.Vector3(p[0], p[1], p[2]);
  const visible = {};       // set or arm name -> shown
  const objects = {};       // name -> THREE.Group currently in the world
  let frameIndex = 0;

  // --- the world -------------------------------------------------------------------------------
  // Whether WebGL renders in software (SwiftShader in headless Chromium, llvmpipe in a VM): there
  // multisampling would take most of the first frame's time, so edges are left unsmoothed.
  function softwareRenderer() {
    const gl = document.createElement('canvas').getContext('webgl');
    const info = gl && gl.getExtension('WEBGL_debug_renderer_info');
    const name = info ? String(gl.getParameter(info.UNMASKED_RENDERER_WEBGL)) : '';
    const lose = gl && gl.getExtension('WEBGL_lose_context');
    if (lose) lose.loseContext();
    return /swiftshader|llvmpipe|software/i.test(name);
  }
  const renderer = new THREE.WebGLRenderer({ antialias: !softwareRenderer() });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setClearColor(0xffffff, 1);
  view.appendChild(renderer.domElement);
  const world = new THREE.Scene();
  world.add(new THREE.AmbientLight(0xffffff, 0.75));
  const sun = new THREE.DirectionalLight(0xffffff, 0.45);
  world.add(sun);
  const camera = new THREE.PerspectiveCamera(35, 1, 0.005, 100);
  camera.up.copy(v3(scene.up));
  const controls = new THREE.OrbitControls(camera, renderer.domElement);
  controls.screenSpacePanning = true;

  // The current frame's data: a motion's frame k, or the static scene.
  const current = () => (frames ? frames[frameIndex] : scene);
  const anchor = () => v3(current().anchor);
  const arms = () => current().arms || [];
  // A set's geometry in the current frame (a motion frame holds only the geometry: points, values,
  // faces, edges), or null when the set failed there.
  // A motion frame's points are placed from its values: ground = basis^T v.
  function geometry(set) {
    if (!frames) return set;
    const g = current().sets[set.name];
    if (!g) return null;
    if (!g.points) g.points = g.values.map((v) => [0, 1, 2].map((a) => v.reduce((sum, x, i) => sum + set.basis[i][a] * x, 0)));
    return g;
  }
  // Where a set's point p (set units) is drawn [m].
  const placed = (set, p) => (set.at_hand ? anchor().add(v3(p).multiplyScalar(1 / set.scale)) : v3(p));

  // Every surface uses one kind of material (Lambert, both sides), lines one and points one: three
  // shader programs in all, since a software renderer (headless Chromium's SwiftShader) takes about
  // 0.1 s to compile each.
  const surface = (options) => new THREE.MeshLambertMaterial(Object.assign({ side: THREE.DoubleSide }, options));

  function cylinder(a, b, radius, material) {
    const length = a.distanceTo(b);
    const mesh = new THREE.Mesh(new THREE.CylinderBufferGeometry(radius, radius, Math.max(length, 1e-6), 12), material);
    mesh.position.copy(a).add(b).multiplyScalar(0.5);
    mesh.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), b.clone().sub(a).normalize());
    return mesh;
  }

  // An arrow from `from` along the unit vector `direction`, `length` long: a shaft and a cone.
  function arrow(from, direction, length, colour, radius) {
    const group = new THREE.Group(), material = surface({ color: colour });
    const head = Math.min(length * 0.3, radius * 8), tip = from.clone().addScaledVector(direction, length);
    const base = from.clone().addScaledVector(direction, length - head);
    group.add(cylinder(from, base, radius, material));
    const cone = new THREE.Mesh(new THREE.ConeBufferGeometry(radius * 3, head, 12), material);
    cone.position.copy(base).add(tip).multiplyScalar(0.5);
    cone.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), direction);
    group.add(cone);
    return group;
  }

  function armGroup(arm) {
    const group = new THREE.Group();
    const bone = surface({ color: arm.colour });
    const base = surface({ color: 0x999999, transparent: true, opacity: 0.6 });
    const joint = surface({ color: 0xffffff, emissive: 0x222222 });
    for (const b of arm.bones) group.add(cylinder(v3(b.from), v3(b.to), b.on_ground ? 0.005 : 0.009, b.on_ground ? base : bone));
    for (const j of arm.joints) {
      const ball = new THREE.Mesh(new THREE.SphereBufferGeometry(0.014, 16, 10), joint);
      ball.position.copy(v3(j));
      group.add(ball);
    }
    const hand = v3(arm.end_effector);
    const colours = [0xff0000, 0x00a000, 0x0000ff];  // the hand frame's x, y, z
    arm.end_effector_axes.forEach((axis, k) => group.add(arrow(hand, v3(axis), 0.05, colours[k], 0.003)));
    return group;
  }

  function polytopeGroup(set, g) {
    const group = new THREE.Group();
    const points = g.points.map((p) => placed(set, p));
    const position = new THREE.BufferGeometry().setFromPoints(points);
    let faces = g.faces;
    if (faces.length === 0 && g.edges.length >= 3 && points.length >= 3)  // a polygon: a fan over its boundary
      faces = g.edges.slice(1, -1).map((e) => [g.edges[0][0], e[0], e[1]]);
    if (faces.length) {
      const mesh = new THREE.BufferGeometry().setFromPoints(points);
      mesh.setIndex([].concat(...faces));
      mesh.computeVertexNormals();
      group.add(new THREE.Mesh(mesh, surface({ color: set.colour, transparent: true, opacity: 0.3, depthWrite: false })));
    }
    const edges = new THREE.BufferGeometry().setFromPoints([].concat(...g.edges.map((e) => [points[e[0]], points[e[1]]])));
    group.add(new THREE.LineSegments(edges, new THREE.LineBasicMaterial({ color: set.colour })));
    group.add(new THREE.Points(position, new THREE.PointsMaterial({ color: set.colour, size: 5, sizeAttenuation: false })));
    return group;
  }

  function ellipsoidGroup(set) {
    const group = new THREE.Group();
    const mesh = new THREE.Mesh(new THREE.SphereBufferGeometry(1, 40, 24),
                                surface({ color: set.colour, transparent: true, opacity: 0.22, depthWrite: false }));
    const A = set.matrix, s = 1 / set.scale, c = placed(set, set.centre);
    mesh.matrixAutoUpdate = false;
    mesh.matrix.set(A[0][0] * s, A[0][1] * s, A[0][2] * s, c.x,
                    A[1][0] * s, A[1][1] * s, A[1][2] * s, c.y,
                    A[2][0] * s, A[2][1] * s, A[2][2] * s, c.z,
                    0, 0, 0, 1);
    group.add(mesh);
    return group;
  }

  function arrowGroup(force) {
    const group = new THREE.Group();
    const f = v3(force.vector), length = f.length() / force.scale;
    if (length > 0) group.add(arrow(anchor(), f.normalize(), length, force.colour, 0.006));
    return group;
  }

  // What the current frame shows under each name: name -> a function making its THREE.Group.
  function makers() {
    const make = {};
    arms().forEach((arm, k) => (make['arm' + k] = () => armGroup(arm)));
    for (const set of scene.sets) {
      if (set.kind === 'ellipsoid') make[set.name] = () => ellipsoidGroup(set);
      else if (geometry(set)) make[set.name] = () => polytopeGroup(set, geometry(set));
    }
    (scene.arrows || []).forEach((force, k) => (make['arrow' + k] = () => arrowGroup(force)));
    return make;
  }
  // Rebuilds what the current frame shows, keeping the toggles; a hidden object is made when it is
  // first shown (setVisible).
  let make = {};
  function build() {
    for (const name of Object.keys(objects)) world.remove(objects[name]), delete objects[name];
    make = makers();
    for (const name of Object.keys(make)) if (visible[name] !== false) show(name);
  }
  function show(name) {
    if (objects[name] || !make[name]) return;
    objects[name] = make[name]();
    world.add(objects[name]);
  }

  // --- the camera: the whole scene, seen from the front, a little from the side and above ---------
  function frameCamera() {
    const box = new THREE.Box3();
    for (const name of Object.keys(objects)) box.expandByObject(objects[name]);
    if (frames) for (const f of frames) for (const arm of f.arms) for (const b of arm.bones) box.expandByPoint(v3(b.from)).expandByPoint(v3(b.to));
    if (box.isEmpty()) box.expandByPoint(anchor());
    const centre = box.getCenter(new THREE.Vector3());
    const radius = Math.max(0.1, box.getSize(new THREE.Vector3()).length() / 2);
    const up = v3(scene.up), forward = v3(scene.forward), lateral = forward.clone().cross(up);
    const direction = forward.clone().add(lateral.multiplyScalar(0.55)).add(up.clone().multiplyScalar(0.35)).normalize();
    controls.target.copy(centre);
    camera.position.copy(centre).add(direction.multiplyScalar(radius / Math.sin((camera.fov / 2) * Math.PI / 180) * 1.05));
    sun.position.copy(camera.position).add(up.clone().multiplyScalar(radius));
    controls.update();
  }

  function resize() {
    const w = view.clientWidth, h = view.clientHeight;
    renderer.setSize(w, h);
    camera.aspect = w / Math.max(h, 1);
    camera.updateProjectionMatrix();
    render();
  }

  function render() { renderer.render(world, camera); }

  // --- the words and the legend -------------------------------------------------------------------
  const format = (x) => (Math.abs(x) >= 1e-12 ? Number(x.toPrecision(6)).toString() : '0');
  function element(tag, text, parent) {
    const e = document.createElement(tag);
    if (text !== undefined) e.textContent = text;
    if (parent) parent.appendChild(e);
    return e;
  }
  function toggle(name, colour, text, parent) {
    const label = element('label', undefined, parent);
    const box = element('input', undefined, label);
    box.type = 'checkbox';
    box.id = 'toggle-' + name;
    box.checked = visible[name] !== false;
    box.addEventListener('change', () => setVisible(name, box.checked));
    const swatch = element('span', undefined, label);
    swatch.className = 'swatch';
    swatch.style.background = colour;
    element('span', text, label);
    return label;
  }
  function legendText(set) {
    let text = set.label + (set.at_hand ? ' — ' + format(set.scale) + ' ' + set.unit + ' per m' : ' — at its place [m]');
    if (set.kind === 'ellipsoid') text += '; radii ' + set.radii.map(format).join(', ') + ' ' + set.unit;
    else if (!frames) text += '; ' + set.values.length + ' vertices';
    return text;
  }
  function words() {
    element('h1', scene.title, side);
    const list = element('ul', undefined, side);
    list.id = 'capkit-words';
    for (const line of scene.lines) element('li', line, list);
    const legend = element('div', undefined, side);
    legend.id = 'capkit-legend';
    element('h1', 'Shown (click to hide)', legend);
    const armList = frames ? frames[0].arms : scene.arms;
    armList.forEach((arm, k) => toggle('arm' + k, arm.colour, arm.label + ' (hand frame x red, y green, z blue, 5 cm)', legend));
    for (const set of scene.sets) toggle(set.name, set.colour, legendText(set), legend).dataset.set = set.name;
    (scene.arrows || []).forEach((force, k) => toggle('arrow' + k, force.colour, force.label, legend));
    element('p', 'Drag: orbit; right drag or shift-drag: pan; wheel: zoom. Hover a vertex for its coordinates.', side);
  }

  // --- hover: the nearest vertex on the screen within 8 px ---------------------------------------
  function project(p) {
    const q = p.clone().project(camera);
    const r = renderer.domElement.getBoundingClientRect();
    return { x: r.left + (q.x + 1) / 2 * r.width, y: r.top + (1 - q.y) / 2 * r.height };
  }
  function vertexText(name, k) {
    const set = scene.sets.find((s) => s.name === name);
    const g = set && geometry(set);
    if (!g || !g.values || k < 0 || k >= g.values.length) return '';
    const lines = [set.label + ', vertex ' + k];
    g.values[k].forEach((x, i) => lines.push(set.coordinates[i] + ' = ' + format(x) + ' ' + set.unit));
    return lines.join('\n');
  }
  function showText(text, at) {
    tip.textContent = text;
    tip.style.display = text ? 'block' : 'none';
    tip.style.left = at.x + 12 + 'px';
    tip.style.top = at.y + 12 + 'px';
  }
  function showVertex(name, k) {
    const set = scene.sets.find((s) => s.name === name);
    const g = set && geometry(set);
    if (!g || !g.points[k]) return showText('', { x: 0, y: 0 });
    showText(vertexText(name, k), project(placed(set, g.points[k])));
  }
  renderer.domElement.addEventListener('mousemove', (event) => {
    let best = null, distance = 8;
    for (const set of scene.sets) {
      const g = geometry(set);
      if (set.kind !== 'polytope' || !g || visible[set.name] === false) continue;
      g.points.forEach((p, k) => {
        const s = project(placed(set, p));
        const d = Math.hypot(s.x - event.clientX, s.y - event.clientY);
        if (d < distance) distance = d, best = [set.name, k];
      });
    }
    if (best) showVertex(best[0], best[1]);
    else showText('', { x: 0, y: 0 });
  });

  function setVisible(name, on) {
    visible[name] = !!on;
    if (on) show(name);
    if (objects[name]) objects[name].visible = !!on;
    const box = document.getElementById('toggle-' + name);
    if (box) box.checked = !!on;
    render();
  }

  function orbit(azimuth, polar) {
    const offset = camera.position.clone().sub(controls.target);
    const toY = new THREE.Quaternion().setFromUnitVectors(camera.up, new THREE.Vector3(0, 1, 0));
    offset.applyQuaternion(toY);
    const s = new THREE.Spherical().setFromVector3(offset);
    s.theta += azimuth;
    s.phi = Math.min(Math.PI - 0.01, Math.max(0.01, s.phi + polar));
    offset.setFromSpherical(s).applyQuaternion(toY.inverse());
    camera.position.copy(controls.target).add(offset);
    controls.update();
  }

  // --- a motion: the slider, play / pause and the plot ---------------------------------------------
  let playing = false, started = 0;
  const plot = scene.plot || null;
  let slider = null, clock = null, button = null, chart = null;
  function drawPlot() {
    if (!chart) return;
    const w = chart.width = timeline.clientWidth, h = chart.height = 110;
    const c = chart.getContext('2d');
    c.clearRect(0, 0, w, h);
    const times = frames.map((f) => f.time), values = plot.values;
    const finite = values.filter((x) => x !== null && isFinite(x));
    const lo = Math.min(...finite, 0), hi = Math.max(...finite, lo + 1e-9);
    const x = (t) => 50 + (t - times[0]) / Math.max(times[times.length - 1] - times[0], 1e-9) * (w - 70);
    const y = (v) => 10 + (hi - v) / (hi - lo) * (h - 30);
    c.strokeStyle = '#999'; c.strokeRect(50, 10, w - 70, h - 30);
    c.fillStyle = '#222'; c.font = '11px sans-serif';
    c.fillText(format(hi), 2, 14); c.fillText(format(lo), 2, h - 20);
    c.fillText(plot.label + ' [' + plot.unit + '] over time [s]', 56, h - 4);
    c.strokeStyle = '#1f77b4'; c.lineWidth = 1.5; c.beginPath();
    let pen = false;
    values.forEach((v, k) => {
      if (v === null || !isFinite(v)) return (pen = false);
      if (pen) c.lineTo(x(times[k]), y(v)); else c.moveTo(x(times[k]), y(v));
      pen = true;
    });
    c.stroke();
    c.strokeStyle = '#d62728'; c.lineWidth = 2; c.beginPath();
    c.moveTo(x(times[frameIndex]), 10); c.lineTo(x(times[frameIndex]), h - 20); c.stroke();
  }
  function setFrame(k) {
    frameIndex = Math.max(0, Math.min(frames.length - 1, Math.round(k)));
    slider.value = frameIndex;
    const v = plot ? plot.values[frameIndex] : null;
    clock.textContent = 't = ' + format(frames[frameIndex].time) + ' s' +
      (plot ? ', ' + plot.label + ' = ' + (v === null ? 'failed' : format(v) + ' ' + plot.unit) : '') +
      (current().note ? ' (' + current().note + ')' : '');
    build();
    drawPlot();
    render();
  }
  function play(on) {
    playing = !!on;
    button.textContent = playing ? 'pause' : 'play';
    if (playing) {
      if (frameIndex >= frames.length - 1) setFrame(0);
      started = performance.now() - (frames[frameIndex].time - frames[0].time) * 1000;
      requestAnimationFrame(step);
    }
  }
  function step(now) {
    if (!playing) return;
    const t = frames[0].time + (now - started) / 1000;
    let k = frameIndex;
    while (k + 1 < frames.length && frames[k + 1].time <= t) ++k;
    if (k !== frameIndex) setFrame(k);
    if (k >= frames.length - 1) return play(false);
    requestAnimationFrame(step);
  }
  function motionControls() {
    const bar = element('div', undefined, timeline);
    bar.style.padding = '6px 8px';
    button = element('button', 'play', bar);
    button.id = 'capkit-play';
    button.addEventListener('click', () => play(!playing));
    slider = element('input', undefined, bar);
    slider.type = 'range'; slider.id = 'capkit-time'; slider.min = 0; slider.max = frames.length - 1; slider.value = 0;
    slider.style.width = '60%'; slider.style.verticalAlign = 'middle';
    slider.addEventListener('input', () => setFrame(Number(slider.value)));
    clock = element('span', '', bar);
    clock.id = 'capkit-clock'; clock.style.marginLeft = '8px';
    if (plot) chart = element('canvas', undefined, timeline), chart.id = 'capkit-plot';
  }

  // --- start ---------------------------------------------------------------------------------------
  for (const set of scene.sets) visible[set.name] = set.visible !== false;
  build();
  words();
  if (frames) motionControls();
  frameCamera();
  controls.addEventListener('change', render);
  window.addEventListener('resize', resize);
  resize();
  if (frames) setFrame(0);
  window.capkitView = {
    ready: true, readyAt: performance.now(), scene, render, setVisible, orbit: (a, p) => (orbit(a, p), render()), project: (p) => project(v3(p)),
    hand: () => (arms().length ? arms()[0].end_effector : current().anchor), vertexText, showVertex,
    visible: (name) => visible[name] !== false, setFrame: (k) => setFrame(k), frame: () => frameIndex,
    play: (on) => play(on),
  };
})();
