// SVG line plots for the HTML report, drawn in the page: no library, a frame cursor that
// follows the playback.
const NS = 'http://www.w3.org/2000/svg';

function el(name, attrs, parent) {
  const e = document.createElementNS(NS, name);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (parent) parent.appendChild(e);
  return e;
}

function niceTicks(lo, hi, count) {
  const span = hi - lo || 1;
  const step = Math.pow(10, Math.floor(Math.log10(span / count)));
  const mult = [1, 2, 5, 10].find((m) => span / (m * step) <= count) || 10;
  const s = mult * step;
  const ticks = [];
  for (let v = Math.ceil(lo / s) * s; v <= hi + 1e-9 * span; v += s) ticks.push(Math.abs(v) < 1e-12 ? 0 : v);
  return ticks;
}

function format(v) {
  const a = Math.abs(v);
  if (a !== 0 && (a >= 1e5 || a < 1e-3)) return v.toExponential(0);
  return String(Number(v.toPrecision(3)));
}

// series: [{ name, color, points: [[x, y], ...], dash, dots }]. Options: title, xLabel, yLabel,
// logY, width, height, cursor (true: a vertical line setCursor(x) moves), vlines: [x, ...].
export function linePlot(parent, series, options = {}) {
  const width = options.width || 560;
  const height = options.height || 170;
  const m = { left: 46, right: 8, top: 8, bottom: 24 };
  const box = document.createElement('div');
  box.className = 'plot';
  if (options.title) {
    const h = document.createElement('h3');
    h.textContent = options.title;
    box.appendChild(h);
  }
  const svg = el('svg', { viewBox: `0 0 ${width} ${height}`, width: '100%', role: 'img' }, box);
  const ty = (y) => (options.logY ? Math.log10(Math.max(Math.abs(y), 1e-300)) : y);
  let xs = [], ys = [];
  for (const s of series)
    for (const [x, y] of s.points)
      if (Number.isFinite(x) && Number.isFinite(y) && (!options.logY || y !== 0)) { xs.push(x); ys.push(ty(y)); }
  if (!xs.length) { xs = [0, 1]; ys = [0, 1]; }
  // Loops, not Math.min(...xs): long clips have more points than a call takes arguments.
  let x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
  for (const x of xs) { x0 = Math.min(x0, x); x1 = Math.max(x1, x); }
  for (const y of ys) { y0 = Math.min(y0, y); y1 = Math.max(y1, y); }
  if (options.yMin !== undefined) y0 = Math.min(y0, options.yMin);
  if (options.yMax !== undefined) y1 = Math.max(y1, options.yMax);
  if (x1 === x0) x1 = x0 + 1;
  if (y1 === y0) { y0 -= 1; y1 += 1; }
  const pad = 0.05 * (y1 - y0);
  y0 -= pad; y1 += pad;
  const px = (x) => m.left + ((x - x0) / (x1 - x0)) * (width - m.left - m.right);
  const py = (y) => height - m.bottom - ((y - y0) / (y1 - y0)) * (height - m.top - m.bottom);
  for (const t of niceTicks(y0, y1, 4)) {
    el('line', { x1: m.left, x2: width - m.right, y1: py(t), y2: py(t), stroke: '#eee' }, svg);
    el('text', { x: m.left - 4, y: py(t) + 3, 'text-anchor': 'end' }, svg).textContent =
      options.logY ? '1e' + Math.round(t) : format(t);
  }
  for (const t of niceTicks(x0, x1, 6))
    el('text', { x: px(t), y: height - m.bottom + 12, 'text-anchor': 'middle' }, svg).textContent = format(t);
  if (options.xLabel) el('text', { x: width - m.right, y: height - 2, 'text-anchor': 'end' }, svg).textContent = options.xLabel;
  if (options.yLabel) el('text', { x: 2, y: m.top + 8 }, svg).textContent = options.yLabel;
  if (!options.logY && y0 < 0 && y1 > 0)
    el('line', { x1: m.left, x2: width - m.right, y1: py(0), y2: py(0), stroke: '#999' }, svg);
  for (const x of options.vlines || [])
    el('line', { x1: px(x), x2: px(x), y1: m.top, y2: height - m.bottom, stroke: '#bbb', 'stroke-dasharray': '3 3' }, svg);
  for (const s of series) {
    const pts = s.points.filter(([x, y]) => Number.isFinite(x) && Number.isFinite(y) && (!options.logY || y !== 0));
    if (s.dots) {
      for (const [x, y] of pts) el('circle', { cx: px(x), cy: py(ty(y)), r: 3, fill: s.color }, svg);
    } else if (pts.length) {
      const d = pts.map(([x, y], i) => `${i ? 'L' : 'M'}${px(x).toFixed(1)},${py(ty(y)).toFixed(1)}`).join('');
      const path = el('path', { d, fill: 'none', stroke: s.color, 'stroke-width': s.width || 1.5 }, svg);
      if (s.dash) path.setAttribute('stroke-dasharray', s.dash);
      el('title', {}, path).textContent = s.name;
    }
  }
  if (options.legend !== false && series.length > 1 && series.length <= 6) {
    let lx = m.left + 6;
    for (const s of series) {
      el('rect', { x: lx, y: m.top + 2, width: 10, height: 3, fill: s.color }, svg);
      const t = el('text', { x: lx + 13, y: m.top + 7 }, svg);
      t.textContent = s.name;
      lx += 20 + 6 * s.name.length;
    }
  }
  let cursor = null;
  if (options.cursor) cursor = el('line', { y1: m.top, y2: height - m.bottom, stroke: '#c33', 'stroke-width': 1 }, svg);
  if (options.note) {
    const n = document.createElement('div');
    n.className = 'note';
    n.textContent = options.note;
    box.appendChild(n);
  }
  parent.appendChild(box);
  return {
    setCursor(x) {
      if (cursor) { const p = px(x); cursor.setAttribute('x1', p); cursor.setAttribute('x2', p); }
    },
  };
}
