// uPlot draws every series of a chart over one x array. Runs of a deck (PARAMETER families,
// reruns, the previous result) usually share their output times (n*PRDEL), but need not: a
// rerun may change FINTIM or PRDEL, and a FINISH condition adds a last row off the grid. So the
// curves are put on the union of their times, with null where a curve has no row (the chart
// spans those gaps).
//
// A time may repeat within one run (a row before and after a switching instant); the k-th
// occurrence of a time in one curve lines up with the k-th occurrence in another.

function sameArray(a, b) {
  if (a === b) return true;
  if (a.length !== b.length) return false;
  for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) return false;
  return true;
}

// curves: [{time: number[], values: (number|null)[]}] -> {x: number[], ys: (number|null)[][]}
export function alignCurves(curves) {
  if (curves.length === 0) return { x: [], ys: [] };
  const first = curves[0].time;
  if (curves.every((c) => sameArray(c.time, first))) {
    return { x: Array.from(first), ys: curves.map((c) => Array.from(c.values, clean)) };
  }
  // Merge the time arrays (each ascending) into their union, counting repeats.
  const x = [];
  const idx = curves.map(() => 0);
  for (;;) {
    let t = Infinity;
    for (let c = 0; c < curves.length; c++) {
      if (idx[c] < curves[c].time.length) t = Math.min(t, curves[c].time[idx[c]]);
    }
    if (t === Infinity) break;
    x.push(t);
    for (let c = 0; c < curves.length; c++) {
      if (idx[c] < curves[c].time.length && curves[c].time[idx[c]] === t) idx[c]++;
    }
  }
  const ys = curves.map((c) => {
    const y = new Array(x.length).fill(null);
    let j = 0;
    for (let i = 0; i < x.length && j < c.time.length; i++) {
      if (c.time[j] === x[i]) y[i] = clean(c.values[j++]);
    }
    return y;
  });
  return { x, ys };
}

// NaN and infinities (a diverged run) would stop uPlot's autoscale; they are gaps instead.
function clean(v) {
  return typeof v === 'number' && Number.isFinite(v) ? v : null;
}
