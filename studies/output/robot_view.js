// The page of `cdpr view` (docs/view.md): the robot and its errors in three.js, rotated, zoomed
// and picked with the mouse. The scene is the JSON of <script id="scene-data"> (written by
// studies/output/view_output.cpp); z is up, lengths in metres. Opened with #selftest, the page
// reports what it drew into <pre id="selftest"> (scripts/browser_check.py reads it).
(function () {
  'use strict';
  const data = JSON.parse(document.getElementById('scene-data').textContent);
  const frameMin = new THREE.Vector3(...data.frame.min);
  const frameMax = new THREE.Vector3(...data.frame.max);
  const size = frameMax.clone().sub(frameMin).length();
  const centre = frameMin.clone().add(frameMax).multiplyScalar(0.5);
  const v = (a) => new THREE.Vector3(a[0], a[1], a[2]);

  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio);
  const host = document.getElementById('view');
  host.appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xffffff);
  const camera = new THREE.PerspectiveCamera(45, 1, size / 1000, size * 20);
  camera.up.set(0, 0, 1);
  camera.position.copy(centre).add(new THREE.Vector3(1.1, -1.4, 0.8).multiplyScalar(size * 0.7));
  const controls = new THREE.OrbitControls(camera, renderer.domElement);
  controls.target.copy(centre);
  scene.add(new THREE.AmbientLight(0xffffff, 0.7));
  const light = new THREE.DirectionalLight(0xffffff, 0.5);
  light.position.set(1, -1, 2);
  scene.add(light);

  // Blue (low) to red (high) for t in [0, 1].
  const heat = (t) => new THREE.Color().setHSL((1 - Math.min(1, Math.max(0, t))) * 0.66, 0.9, 0.45);
  const tagged = (object, kind, index) => { object.userData = { kind: kind, index: index }; scene.add(object); return object; };
  const line = (points, material) => new THREE.Line(new THREE.BufferGeometry().setFromPoints(points), material);
  const ball = (radius, color) => new THREE.Mesh(new THREE.SphereBufferGeometry(radius, 16, 12),
                                                 new THREE.MeshLambertMaterial({ color: color }));
  const box = (b, color) => new THREE.Box3Helper(new THREE.Box3(v(b.min), v(b.max)), new THREE.Color(color));

  tagged(box(data.frame, 0x999999), 'frame', 0);
  data.pulleys.forEach((p, i) => {
    const marker = tagged(ball(size * 0.008, 0x333333), 'pulley', i);
    marker.position.copy(v(p.A));
    const axis = v(p.axis).multiplyScalar(size * 0.04);
    tagged(line([v(p.A).sub(axis), v(p.A).add(axis)], new THREE.LineBasicMaterial({ color: 0x7a4bd6 })), 'axis', i);
    if (p.H) tagged(line([v(p.A), v(p.H)], new THREE.LineBasicMaterial({ color: 0x333333 })), 'lever', i);
  });
  data.winches.forEach((c, i) => {
    const winch = tagged(new THREE.Mesh(new THREE.BoxBufferGeometry(1, 1, 1).scale(size * 0.012, size * 0.012, size * 0.012),
                                        new THREE.MeshLambertMaterial({ color: 0x8a5a00 })), 'winch', i);
    winch.position.copy(v(c));
  });
  data.cables.forEach((c, i) => {
    const points = c.path.map(v);
    const known = c.tension !== null;
    const material = c.slack || !known
      ? new THREE.LineDashedMaterial({ color: 0x999999, dashSize: size * 0.01, gapSize: size * 0.006 })
      : new THREE.LineBasicMaterial({ color: heat(c.tension / data.max_tension) });
    const cable = tagged(line(points, material), 'cable', i);
    if (c.slack || !known) cable.computeLineDistances();
  });
  const pose = data.pose;
  tagged(ball(size * 0.01, 0x1b9e3a), 'desired', 0).position.copy(v(pose.p_des));
  tagged(ball(size * 0.01, 0xd62728), 'reached', 0).position.copy(v(pose.p));
  pose.anchors.forEach((b, i) => tagged(line([v(pose.p), v(b)], new THREE.LineBasicMaterial({ color: 0xd62728 })), 'platform', i));
  const boxColours = { RW_max: 0x1f77b4, RW_C: 0xff7f0e };
  data.boxes.forEach((b, i) => tagged(box(b, boxColours[b.name] || 0x17becf), 'box', i));

  // The study's field: a point per node at p_des, coloured by its error, and an arrow to the
  // reached pose drawn `scale` times longer.
  const field = data.field;
  let nodes = null, errorMax = 0, scale = 1;
  if (field) {
    const col = (name) => field.columns.indexOf(name);
    const [xd, yd, zd, x, y, z, err, st] = ['x_des', 'y_des', 'z_des', 'x', 'y', 'z', 'error', 'status'].map(col);
    const rows = field.rows;
    // A node whose solve reached no equilibrium has no reached pose to point to.
    const reached = (r) => st < 0 || ['converged', 'over_tension', 'slack', 'unstable'].includes(r[st]);
    const errors = rows.map((r) => (reached(r) ? Number(r[err]) : NaN));
    errorMax = Math.max(1e-12, ...errors.filter(Number.isFinite));
    scale = Math.max(1, Math.round(size * 0.03 / errorMax));
    const positions = [], colours = [], arrows = [];
    rows.forEach((r, k) => {
      const from = new THREE.Vector3(Number(r[xd]), Number(r[yd]), Number(r[zd]));
      positions.push(from.x, from.y, from.z);
      const c = Number.isFinite(errors[k]) ? heat(errors[k] / errorMax) : new THREE.Color(0xaaaaaa);
      colours.push(c.r, c.g, c.b);
      if (!reached(r)) return;
      const to = new THREE.Vector3(Number(r[x]), Number(r[y]), Number(r[z])).sub(from).multiplyScalar(scale).add(from);
      arrows.push(from, to);
    });
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.Float32BufferAttribute(positions, 3));
    geometry.setAttribute('color', new THREE.Float32BufferAttribute(colours, 3));
    nodes = tagged(new THREE.Points(geometry, new THREE.PointsMaterial({ size: 6, sizeAttenuation: false, vertexColors: true })),
                   'nodes', 0);
    tagged(new THREE.LineSegments(new THREE.BufferGeometry().setFromPoints(arrows),
                                  new THREE.LineBasicMaterial({ color: 0x555555 })), 'arrows', 0);
  }

  const panel = document.getElementById('panel');
  const escape = (s) => String(s).replace(/[&<>]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;' })[c]);
  const mm = (m) => (1e3 * m).toFixed(2) + ' mm';
  function showPose() {
    const tensions = data.cables.map((c, i) => `t${i + 1} ${c.tension === null ? '-' : c.tension.toFixed(1)}`).join(', ');
    panel.innerHTML = `<b>${escape(data.robot)}</b><br>p_des (${pose.p_des.map((a) => a.toFixed(3)).join(', ')}) m, ` +
      `${escape(pose.status)}, error ${mm(pose.error)}<br>tensions (N): ${escape(tensions)}` +
      (field ? `<br>${field.rows.length} nodes of ${escape(field.source)}` +
        (field.rows.length < field.rows_in_file ? ` (every ${Math.ceil(field.rows_in_file / field.rows.length)}th of ` +
          `${field.rows_in_file}, to keep the page small)` : '') + '; click one to see its row' : '');
  }
  // The CSV row of node k, as the file has it.
  function pick(k) {
    const cells = field.columns.map((c, j) => `<tr><td>${escape(c)}</td><td>${escape(field.rows[k][j])}</td></tr>`).join('');
    panel.innerHTML = `<b>node ${k + 1}</b> of ${escape(field.source)}<table>${cells}</table>`;
    return panel.textContent;
  }
  const raycaster = new THREE.Raycaster();
  raycaster.params.Points.threshold = size * 0.01;
  renderer.domElement.addEventListener('click', (event) => {
    if (!nodes) return;
    const r = renderer.domElement.getBoundingClientRect();
    const mouse = new THREE.Vector2(((event.clientX - r.left) / r.width) * 2 - 1, -((event.clientY - r.top) / r.height) * 2 + 1);
    raycaster.setFromCamera(mouse, camera);
    const hit = raycaster.intersectObject(nodes)[0];
    if (hit) pick(hit.index); else showPose();
  });
  document.getElementById('legend').innerHTML =
    `tension 0 <span class="bar"></span> ${data.max_tension.toFixed(0)} N (T_a); slack or outside the set: dashed` +
    (field ? `<br>error 0 <span class="bar"></span> ${mm(errorMax)}; arrows to the reached pose ×${scale}` : '') +
    `<br>green: desired pose, red: reached; boxes: ${data.boxes.map((b) => b.name).join(', ') || 'none'}`;
  showPose();

  function resize() {
    renderer.setSize(host.clientWidth, host.clientHeight);
    camera.aspect = host.clientWidth / Math.max(1, host.clientHeight);
    camera.updateProjectionMatrix();
  }
  window.addEventListener('resize', resize);
  resize();
  (function animate() { requestAnimationFrame(animate); controls.update(); renderer.render(scene, camera); })();

  if (location.hash === '#selftest') {
    renderer.render(scene, camera);
    const count = (kind) => scene.children.filter((o) => o.userData.kind === kind).length;
    const report = { errors: window.cdprErrors, cables: count('cable'), pulleys: count('pulley'), winches: count('winch'),
                     boxes: count('box'), nodes: field ? field.rows.length : 0,
                     picked: field && field.rows.length ? pick(0) : null, row: field && field.rows.length ? field.rows[0] : null };
    document.getElementById('selftest').textContent = JSON.stringify(report);
  }
})();
