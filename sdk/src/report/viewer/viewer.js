// The HTML report's page: playback controls, the chapter's figures and the report's numbers.
// window.poiseViewer exposes the playback state to the browser test
// (tools/report-viewer/browser_test.js).
import { ReportScene } from 'poise/scene.js';
import { linePlot } from 'poise/plots.js';

const data = JSON.parse(document.getElementById('poise-data').textContent);
const report = data.report;
const dt = report.trajectory.dt || data.dt;
const frames = report.trajectory.frames.length;
const duration = Math.max(frames - 1, 0) * dt;
const $ = (id) => document.getElementById(id);

const viewer = { ready: false, playing: true, seconds: 0, speed: 1, loop: true, frames, dt };
window.poiseViewer = viewer;

function fmt(v, digits = 3) {
  if (v === null || v === undefined) return '-';
  if (typeof v === 'boolean') return v ? 'yes' : 'no';
  if (typeof v !== 'number') return String(v);
  const a = Math.abs(v);
  return a !== 0 && (a < 1e-3 || a >= 1e6) ? v.toExponential(2) : String(Number(v.toPrecision(digits + 1)));
}

// ---- status ---------------------------------------------------------------------------------
const status = $('status');
status.textContent = `${report.status}: ${report.message || ''}`;
status.classList.add(report.status === 'solved' ? 'solved' : 'failed');

// ---- verdict --------------------------------------------------------------------------------
// Physically valid means every check of the cleaned motion within its threshold (docs/report.md,
// "The verdict"): the residuals of Newton's and Euler's laws, the feet's penetration, the
// contact complementarity, the friction cone, the joints' gaps and the stance feet's sliding.
// window.poiseViewer.verdict holds the outcome for the browser test.
const VALIDITY_LIMITS = [
  { label: 'Newton residual', key: ['residuals', 'force_max_bw'], limit: 1e-3, unit: 'bw' },
  { label: 'Euler residual', key: ['residuals', 'torque_max_bwm'], limit: 1e-3, unit: 'bw m' },
  { label: 'penetration', key: ['residuals', 'penetration_max_mm'], limit: 1, unit: 'mm' },
  { label: 'complementarity', key: ['residuals', 'complementarity_max'], limit: 1e-4, unit: 'ref. units' },
  { label: 'friction cone', key: ['residuals', 'friction_cone_max_n'], limit: 1, unit: 'N' },
  { label: 'joint gap', key: ['residuals', 'joint_gap_max_mm'], limit: 1, unit: 'mm' },
  { label: 'foot sliding', key: ['feet', 'sliding_mm_per_contact_frame'], limit: 2, unit: 'mm per contact frame' },
];

function renderVerdict() {
  const box = $('verdict');
  const checks = VALIDITY_LIMITS.map((c) => {
    const section = report[c.key[0]] || {};
    const value = section[c.key[1]];
    const known = typeof value === 'number' && Number.isFinite(value);
    return { ...c, value: known ? value : null, pass: known && Math.abs(value) <= c.limit };
  });
  const valid = checks.every((c) => c.pass);
  box.className = valid ? 'valid' : 'invalid';
  const h = document.createElement('h2');
  h.textContent = valid ? 'Physically valid' : 'Not physically valid';
  box.appendChild(h);
  const ir = report.input_residuals || {}, r = report.residuals || {};
  const hogLine = document.createElement('span');
  hogLine.className = 'hog';
  hogLine.textContent = `hand of god (external force beyond the feet), max: ${fmt(ir.hand_of_god_max_bw)} bw `
    + `in the input \u2192 ${fmt(r.hand_of_god_max_bw)} bw cleaned`;
  box.appendChild(hogLine);
  const list = document.createElement('ul');
  for (const c of checks) {
    const li = document.createElement('li');
    li.className = c.pass ? 'pass' : 'fail';
    // A check the report does not carry (an older report) cannot be passed.
    li.textContent = c.value === null ? `${c.label}: not in this report (limit ${fmt(c.limit)} ${c.unit})`
      : `${c.label} ${fmt(c.value)} ${c.pass ? '\u2264' : '>'} ${fmt(c.limit)} ${c.unit}`;
    list.appendChild(li);
  }
  const status = document.createElement('li');
  status.className = 'info';
  status.textContent = `solver: ${report.status}`;
  list.appendChild(status);
  for (const [key, label] of [['cleaned_ff', 'ragdoll with feedforward'], ['cleaned_tracking', 'ragdoll, tracking controller']]) {
    const ff = report.bullet && report.bullet[key];
    if (!ff) continue;
    const li = document.createElement('li');
    li.className = 'info';
    li.textContent = `${label}: ${ff.fell ? `fell at ${fmt(ff.fell_at_s)} s` : 'stayed up'}`
      + `, tracking RMS ${fmt(ff.tracking_rms_mm)} mm`;
    list.appendChild(li);
  }
  box.appendChild(list);
  const note = document.createElement('div');
  note.className = 'note';
  note.textContent = 'Valid: every check at or under its threshold (the largest value over the motion, foot sliding its mean; '
    + 'bw = body weight; complementarity in the reference units of docs/report.md). The ragdoll line is '
    + 'shown, not judged: a box foot may roll off a valid one-corner stance (docs/ragdoll.md).';
  box.appendChild(note);
  viewer.verdict = { valid, checks: checks.map(({ label, value, limit, pass }) => ({ label, value, limit, pass })) };
}
renderVerdict();

// ---- plots ----------------------------------------------------------------------------------
const plots = $('plots');
const cursors = [];
const frameAxis = (values, first = 0) => values.map((v, i) => [first + i, v]);

function cornerGrid(title, note, draw) {
  const box = document.createElement('div');
  box.className = 'plot';
  box.innerHTML = `<h3>${title}</h3>`;
  const grid = document.createElement('div');
  grid.className = 'corners';
  box.appendChild(grid);
  report.contacts.forEach((c, k) => cursors.push(draw(grid, c, k)));
  const n = document.createElement('div');
  n.className = 'note';
  n.textContent = note;
  box.appendChild(n);
  plots.appendChild(box);
}

cornerGrid('Contact gap per foot corner (chapter Figure 4.7.2), mm',
  'orange: raw retargeted input, blue: cleaned; below zero the corner is inside the ground',
  (grid, c) => linePlot(grid, [
    { name: 'input', color: '#e0803a', points: frameAxis(c.frames.map((f) => f.reference_gap_mm)) },
    { name: 'output', color: '#3a7be0', points: frameAxis(c.frames.map((f) => f.gap_mm)) },
  ], { title: c.name, width: 200, height: 110, cursor: true, legend: false, yMin: 0 }));

cornerGrid('Normal force per foot corner, N', 'the cleaned motion\'s ground force, friction not included',
  (grid, c) => linePlot(grid, [
    { name: 'normal force', color: '#2a2', points: frameAxis(c.frames.map((f) => f.force[1])) },
  ], { title: c.name, width: 200, height: 110, cursor: true, legend: false, yMin: 0 }));

const hog = data.hand_of_god;
cursors.push(linePlot(plots, [
  { name: 'input', color: '#e0803a', points: frameAxis(hog.input_bw, hog.first_frame) },
  { name: 'output', color: '#3a7be0', points: frameAxis(hog.output_bw, hog.first_frame) },
], { title: 'Hand of god: external force the motion needs beyond the feet, body weights', xLabel: 'frame',
  cursor: true, yMin: 0 }));

const palette = (i, n) => `hsl(${Math.round((360 * i) / n)}, 65%, 45%)`;
const joints = report.rig.joints.length;
const torqueSeries = [];
for (let j = 0; j < joints; ++j) {
  const child = report.rig.links[j + 1];
  torqueSeries.push({
    name: child ? child.name : `joint ${j}`, color: palette(j, joints), width: 1,
    points: report.trajectory.frames.map((f, t) => [t, Math.hypot(...f.joints[j].torque)]),
  });
}
cursors.push(linePlot(plots, torqueSeries, { title: 'Joint torque magnitudes, N m (hover a line for its joint)',
  xLabel: 'frame', cursor: true, legend: false, yMin: 0 }));

// Solver progress: every iteration of every continuation step on one axis.
const progress = data.progress;
const steps = report.solver.steps || [];
const iterationAxis = [];
const boundaries = [];
let offset = 0, lastStep = -1, lastIt = 0;
for (const [step, it] of progress) {
  if (step !== lastStep) {
    if (lastStep >= 0) offset += lastIt + 1;
    if (step > 0) boundaries.push(offset);
    lastStep = step;
  }
  lastIt = it;
  iterationAxis.push(offset + it);
}
const stepEnds = steps.map((_, s) => {
  let end = null;
  progress.forEach(([step], i) => { if (step === s) end = iterationAxis[i]; });
  return end;
});
linePlot(plots, [
  { name: '|objective|', color: '#3a7be0', points: progress.map((p, i) => [iterationAxis[i], p[2]]) },
  { name: 'infeasibility', color: '#c33', points: progress.map((p, i) => [iterationAxis[i], p[3]]) },
  { name: 'complementarity (step end)', color: '#2a2', dots: true,
    points: steps.map((s, i) => [stepEnds[i], s.complementarity_max]).filter(([x]) => x !== null) },
], { title: 'Solver progress per continuation step (dashed: next step)', xLabel: 'iteration', logY: true,
  vlines: boundaries,
  note: 'objective SI-valued; infeasibility in the solver\'s scaled units; complementarity in reference units' });

const bullet = report.bullet;
if (bullet) {
  const colors = { cleaned_ff: '#3a7be0', cleaned_pd: '#6a4be0', input_pd: '#e0803a', cleaned_tracking: '#2a9d4a',
    input_tracking: '#c0392b' };
  const series = Object.entries(bullet).filter(([, b]) => b && Array.isArray(b.error_mm))
    .map(([name, b]) => ({ name, color: colors[name] || '#555', points: frameAxis(b.error_mm) }));
  if (series.length)
    cursors.push(linePlot(plots, series, { title: 'Bullet ragdoll playback: tracking error, mm', xLabel: 'frame',
      cursor: true, yMin: 0 }));
}

// ---- tables ---------------------------------------------------------------------------------
function table(title, head, rows) {
  const box = document.createElement('div');
  const h = document.createElement('h2');
  h.textContent = title;
  box.appendChild(h);
  const t = document.createElement('table');
  const tr = (cells, tag) => `<tr>${cells.map((c) => `<${tag}>${c}</${tag}>`).join('')}</tr>`;
  const esc = (s) => String(s).replace(/[&<>]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;' })[c]);
  t.innerHTML = (head ? tr(head.map(esc), 'th') : '') + rows.map((r) => tr(r.map((c) => esc(fmt(c))), 'td')).join('');
  box.appendChild(t);
  $('tables').appendChild(box);
}
function inputPenetrationMm() {
  let deepest = 0;
  for (const c of report.contacts) for (const f of c.frames) deepest = Math.min(deepest, f.reference_gap_mm);
  return -deepest;
}
const r = report.residuals || {}, ir = report.input_residuals || {}, dev = report.deviation || {};
const solver = report.solver || {};
table('Physical validity', ['', 'raw input', 'cleaned'], [
  ['hand of god, max (bw)', ir.hand_of_god_max_bw, r.hand_of_god_max_bw],
  ['hand of god, mean (bw)', ir.hand_of_god_mean_bw, null],
  ['hand of god moment, max (bw m)', ir.hand_of_god_torque_max_bwm, null],
  ['Newton residual, max (bw)', null, r.force_max_bw],
  ['Euler residual, max (bw m)', null, r.torque_max_bwm],
  ['joint gap, max (mm)', null, r.joint_gap_max_mm],
  ['penetration, max (mm)', inputPenetrationMm(), r.penetration_max_mm],
  ['friction cone violation, max (N)', null, r.friction_cone_max_n],
  ['complementarity, max (reference units)', null, r.complementarity_max],
]);
table('Deviation from the input (chapter Table 4.7.5)', null, [
  ['link position RMS (mm)', dev.link_position_rms_mm],
  ['COM RMS (mm)', dev.com_rms_mm],
  ['orientation RMS (deg)', dev.orientation_rms_deg],
]);
table('Solver', null, [
  ['method', solver.method], ['frames', report.frames], ['cyclic', report.cyclic],
  ['total time (s)', solver.total_seconds], ['iterations', solver.total_iterations],
  ['evaluations (s)', solver.eval_seconds], ['linear solver and Ipopt (s)', solver.linear_solver_seconds],
  ['scaling (kg, m, s)', solver.scaling ? (solver.scaling.enabled
    ? `${fmt(solver.scaling.mass_kg)}, ${fmt(solver.scaling.length_m)}, ${fmt(solver.scaling.time_s)}` : 'off') : '-'],
  ['variables', solver.size && solver.size.variables], ['constraints', solver.size && solver.size.constraints],
]);
table('Continuation steps (chapter Tables 4.7.2-4.7.3)', ['step', 'param', 'iterations', 'seconds', 'objective',
  'complementarity', 'status'], steps.map((s, i) => [i + 1, s.param, s.iterations, s.seconds, s.objective,
  s.complementarity_max, s.ipopt_status]));
if (bullet) {
  // Both controllers' runs side by side: pd (cleaned_ff, cleaned_pd, input_pd) and tracking.
  table('Bullet ragdoll playback', ['run', 'controller', 'tracking RMS (mm)', 'tracking max (mm)', 'root drift (m)',
    'fell', 'fell at (s)'],
    Object.entries(bullet).filter(([, b]) => b && Array.isArray(b.error_mm))  // the runs, not "options"
      .map(([name, b]) => [name, name.endsWith('_tracking') ? 'tracking' : 'pd', b.tracking_rms_mm, b.tracking_max_mm,
        b.root_drift_m, b.fell, b.fell_at_s]));
}
const src = report.source || {};
table('Source', null, [['file', src.path], ['animation', src.animation], ['bone map', src.bone_map],
  ['unit', src.unit], ['three.js', data.three_version]]);

// ---- playback -------------------------------------------------------------------------------
const scene = new ReportScene($('view'), data);
const scrubber = $('scrubber');
scrubber.max = String(Math.max(frames - 1, 0));
const frameOf = (seconds) => Math.min(frames - 1, Math.max(0, Math.round(seconds / dt)));

function draw() {
  const frame = frameOf(viewer.seconds);
  scene.show(frame, viewer.seconds, $('arrows').checked);
  scrubber.value = String(frame);
  $('frame-label').textContent = `frame ${frame + 1}/${frames}  ${viewer.seconds.toFixed(3)} s`;
  for (const c of cursors) c.setCursor(frame);
  viewer.frame = frame;
}

function setPlaying(on) {
  viewer.playing = on;
  $('play').textContent = on ? 'Pause' : 'Play';
}
$('play').addEventListener('click', () => {
  if (!viewer.playing && viewer.seconds >= duration) viewer.seconds = 0;
  setPlaying(!viewer.playing);
});
scrubber.addEventListener('input', () => {
  setPlaying(false);
  viewer.seconds = Number(scrubber.value) * dt;
  draw();
});
$('speed').addEventListener('change', (e) => { viewer.speed = Number(e.target.value); });
$('loop').addEventListener('change', (e) => { viewer.loop = e.target.checked; });
$('layout').addEventListener('change', (e) => { scene.layout(e.target.value); draw(); });
$('arrows').addEventListener('change', draw);
$('mesh').addEventListener('change', (e) => { scene.showMesh(e.target.checked); draw(); });

viewer.time = () => viewer.seconds;
viewer.play = () => setPlaying(true);
viewer.pause = () => setPlaying(false);
viewer.setFrame = (f) => { viewer.seconds = Math.min(frames - 1, Math.max(0, f)) * dt; draw(); };
viewer.outputPelvis = () => scene.output.pelvis(viewer.frame).toArray();

let last = null;
function tick(now) {
  if (last !== null && viewer.playing && frames > 1) {
    viewer.seconds += ((now - last) / 1000) * viewer.speed;
    if (viewer.seconds > duration) {
      if (viewer.loop) viewer.seconds %= duration;
      else { viewer.seconds = duration; setPlaying(false); }
    }
  }
  last = now;
  draw();
  requestAnimationFrame(tick);
}

scene.loadMeshes().then((hasMesh) => {
  $('mesh-toggle').hidden = !hasMesh;
  draw();
  viewer.ready = true;
  requestAnimationFrame(tick);
}).catch((e) => {
  $('error').textContent = 'could not load the character mesh: ' + e.message;
  console.error(e);
});
