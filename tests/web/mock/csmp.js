// A stand-in for build-web/site/csmp.js that follows web/wasm/README.md's contract, for
// developing and unit-testing the page without the real module. It does NOT interpret CSMP:
// it reads PARAMETER/TIMER/PRINT cards and makes up curves that depend on the values, so the
// page's logic (plots, overrides, diagnostics, trace stepping, progress, stop) can be driven.
// Never shipped: `node web/build.mjs OUTDIR --mock` copies it only when asked.
/* eslint-disable no-var */
var createCsmp = (function () {
  function cards(text) {
    var out = [];
    text.split('\n').forEach(function (line, i) {
      var card = line.slice(0, 72);
      if (!card.trim() || card[0] === '*') return;
      out.push({ line: i + 1, text: card });
    });
    return out;
  }

  function analyse(req) {
    var diagnostics = [];
    var parameters = [];
    var names = [];
    var timer = { FINTIM: 1, PRDEL: 0.1 };
    var titles = [];
    var runs = 1;
    var slow = /MOCKSLOW/.test(req.text);
    var printSource = null;
    var files = req.files || {};
    var sources = [{ file: req.file, text: req.text }];
    Object.keys(files).forEach(function (f) { sources.unshift({ file: f, text: files[f] }); });
    sources.forEach(function (src) {
      var fortran = false;
      cards(src.text).forEach(function (c) {
        var word = (c.text.trim().split(/[\s=,]/)[0] || '').toUpperCase();
        if (fortran) { if (word === 'ENDJOB') fortran = false; return; }
        if (word === 'STOP') { fortran = true; return; }
        var depth = 0;
        for (var k = 0; k < c.text.length; k++) {
          if (c.text[k] === '(') depth++;
          if (c.text[k] === ')') depth--;
          if (depth < 0) break;
        }
        if (src.file === req.file && depth !== 0 && !/\.\.\.\s*$/.test(c.text)) {
          diagnostics.push({ severity: 'error', file: src.file, line: c.line,
            column: c.text.indexOf('(') + 1, message: 'unbalanced parentheses', card: c.text,
            text: src.file + ':' + c.line + ': error: unbalanced parentheses' });
        }
        if (/^(PARAM|PARAMETER|CONSTANT|CONST|INCON)$/.test(word)) {
          var re = /([A-Z][A-Z0-9]*)\s*=\s*\(?([-+0-9.E]+)/gi, m;
          while ((m = re.exec(c.text))) {
            parameters = parameters.filter(function (p) { return p.name !== m[1].toUpperCase(); });
            parameters.push({ name: m[1].toUpperCase(), kind: word.indexOf('PARAM') === 0 ? 'PARAMETER' : word.indexOf('CONST') === 0 ? 'CONSTANT' : 'INCON',
              value: Number(m[2]), line: c.line, column: m.index + m[0].length - m[2].length + 1 });
          }
        }
        if (word === 'TIMER') {
          var r2 = /(FINTIM|PRDEL)\s*=\s*([-+0-9.E]+)/gi, m2;
          while ((m2 = r2.exec(c.text))) timer[m2[1].toUpperCase()] = Number(m2[2]);
        }
        if (word === 'PRINT' || word === 'OUTPUT') {
          if (printSource !== src.file) { names = []; printSource = src.file; }
          c.text.trim().slice(word.length).split(/[\s,.]+/).forEach(function (n) {
            if (n && names.indexOf(n.toUpperCase()) < 0) names.push(n.toUpperCase());
          });
        }
        if (word === 'TITLE') titles.push(c.text.trim().slice(5).trim());
        if (word === 'END' && src.file === req.file) runs++;
      });
    });
    runs = Math.max(1, runs - 1);
    var set = req.set || {};
    parameters.forEach(function (p) { if (p.name in set) p.value = set[p.name]; });
    return { diagnostics: diagnostics, parameters: parameters, names: names, timer: timer,
      titles: titles, runs: runs, slow: slow };
  }

  function simulate(a) {
    var gain = a.parameters.reduce(function (s, p) { return s + p.value; }, 1);
    var out = [];
    var n = Math.max(2, Math.min(20000, Math.round(a.timer.FINTIM / a.timer.PRDEL) + 1));
    for (var r = 0; r < a.runs; r++) {
      var time = [], columns = {};
      a.names.forEach(function (nm) { columns[nm] = []; });
      for (var i = 0; i < n; i++) {
        var t = i * a.timer.PRDEL;
        time.push(t);
        a.names.forEach(function (nm, j) {
          columns[nm].push(j === 0 ? Math.round(gain * Math.sin(t)) : gain * Math.sin(t * (j + 1) + r) / (r + 1));
        });
        if ((a.slow || n > 10000) && typeof globalThis.csmpProgress === 'function' && i % 50 === 0) {
          var until = Date.now() + 20;
          while (Date.now() < until) { /* pretend to compute */ }
          globalThis.csmpProgress(t, a.timer.FINTIM);
        }
      }
      out.push({ number: r + 1, title: a.titles[r] || a.titles[0] || '', family: '', method: 'RKS',
        names: a.names.slice(), stairs: a.names.slice(0, 1), time: time, columns: columns });
    }
    return out;
  }

  function listing(runs) {
    var s = '';
    runs.forEach(function (run) {
      s += '1' + run.title + '\n\n   TIME     ' + run.names.join('          ') + '\n';
      run.time.forEach(function (t, i) {
        s += ' ' + t.toExponential(4) + run.names.map(function (n) { return ' ' + run.columns[n][i].toExponential(4); }).join('') + '\n';
      });
    });
    return s;
  }

  function csv(runs) {
    if (!runs.length) return '';
    var s = 'RUN,TIME,' + runs[0].names.join(',') + '\n';
    runs.forEach(function (run) {
      run.time.forEach(function (t, i) {
        s += run.number + ',' + t + run.names.map(function (n) { return ',' + run.columns[n][i]; }).join('') + '\n';
      });
    });
    return s;
  }

  var api = {
    translate: function (json) {
      var req = JSON.parse(json), a = analyse(req);
      var ok = !a.diagnostics.some(function (d) { return d.severity === 'error'; });
      return JSON.stringify({ ok: ok, diagnostics: a.diagnostics, sort: a.names, parameters: a.parameters, runs: a.runs });
    },
    run: function (json) {
      var t0 = Date.now();
      var req = JSON.parse(json), a = analyse(req);
      var ok = !a.diagnostics.some(function (d) { return d.severity === 'error'; });
      var runs = ok ? simulate(a) : [];
      return JSON.stringify({ ok: ok, status: ok ? 'ok' : 'model error', exit_code: ok ? 0 : 65,
        diagnostics: a.diagnostics, listing: listing(runs), csv: csv(runs), runs: runs, ms: Date.now() - t0 });
    },
    explain: function (json) {
      var req = JSON.parse(json), a = analyse(req);
      var dot = 'digraph csmp {\n  rankdir=LR;\n' + a.names.map(function (n, i) {
        return '  "' + n + '" -> "' + (a.names[i + 1] || 'TIME') + '";\n';
      }).join('') + '}\n';
      return JSON.stringify({ ok: true, diagnostics: a.diagnostics,
        text: 'MOCK EXPLAIN\n' + a.names.map(function (n) { return n + ' = ...'; }).join('\n'), dot: dot });
    },
    trace: function (json) {
      var req = JSON.parse(json), a = analyse(req);
      var passes = [];
      for (var p = 0; p < (req.passes || 8); p++) {
        var values = {};
        a.names.forEach(function (n, j) { values[n] = Math.sin(p + j); });
        passes.push({ pass: p + 1, time: (req.from || 0) + 0.01 * Math.floor(p / 4), keep: p % 4 === 0 ? 1 : 0,
          stage: 'stage ' + (p % 4 + 1), step: Math.floor(p / 4) + 1, committed: p % 4 === 3, fired: [], values: values });
      }
      return JSON.stringify({ ok: true, diagnostics: a.diagnostics, method: 'RKS', variables: a.names, text: 'MOCK TRACE\n', passes: passes });
    },
  };
  return function createCsmp() { return Promise.resolve(api); };
})();
if (typeof module === 'object' && module.exports) module.exports = createCsmp;
