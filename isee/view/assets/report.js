// isee run pages: the report (isee report) and, through the same functions, the live dashboard.
// IseeRunView.render(root, data) builds the sections of a run from its history JSON
// (isee/view/run_history.hpp) and, for a report, the best controller's results; update(data)
// refreshes the charts and tables in place (the dashboard calls it on every poll).
// (Inlined into <script>: this file must never contain a closing script tag.)
(function () {
  'use strict';

  var PALETTE = ['#1f77b4', '#d62728', '#2ca02c', '#9467bd', '#ff7f0e', '#17becf', '#8c564b', '#e377c2'];

  function el(tag, attrs, children) {
    var e = document.createElement(tag);
    if (attrs) Object.keys(attrs).forEach(function (k) {
      if (k === 'text') e.textContent = attrs[k];
      else if (k === 'class') e.className = attrs[k];
      else e.setAttribute(k, attrs[k]);
    });
    (children || []).forEach(function (c) { if (c) e.appendChild(c); });
    return e;
  }

  function fmt(v, digits) {
    if (v === null || v === undefined || (typeof v === 'number' && !isFinite(v))) return '–';
    if (typeof v !== 'number') return String(v);
    var d = digits === undefined ? 4 : digits;
    return Math.abs(v) >= 1e5 || (Math.abs(v) < 1e-3 && v !== 0) ? v.toExponential(2) : Number(v.toPrecision(d)).toString();
  }

  function duration(s) {
    if (!isFinite(s)) return '–';
    if (s < 120) return s.toFixed(1) + ' s';
    if (s < 7200) return (s / 60).toFixed(1) + ' min';
    return (s / 3600).toFixed(2) + ' h';
  }

  function points(xs, ys) {
    var out = [];
    for (var i = 0; i < xs.length; i++) out.push({ x: xs[i], y: ys[i] === null ? NaN : ys[i] });
    return out;
  }

  function lineChart(box, spec) {
    var canvas = el('canvas');
    box.appendChild(canvas);
    var chart = new Chart(canvas.getContext('2d'), {
      type: 'line',
      data: { datasets: spec.datasets },
      options: {
        animation: false, responsive: true, maintainAspectRatio: false, parsing: false, normalized: true, spanGaps: true,
        interaction: { mode: 'nearest', axis: 'x', intersect: false },
        elements: { point: { radius: 0, hitRadius: 6 }, line: { borderWidth: 1.6 } },
        plugins: {
          title: { display: true, text: spec.title, font: { size: 13 } },
          legend: { labels: { boxWidth: 14, font: { size: 11 }, filter: function (item, data) { return data.datasets[item.datasetIndex].legend !== false; } } },
          tooltip: { callbacks: { label: function (c) { return c.dataset.label + ': ' + fmt(c.parsed.y); } } }
        },
        scales: spec.scales
      }
    });
    chart.$isee = spec.name;
    return chart;
  }

  function fitnessDatasets(p) {
    var g = p.generation;
    return [
      { label: '10 % quantile', legend: false, data: points(g, p.q10), borderColor: 'rgba(31,119,180,0.25)', backgroundColor: 'rgba(31,119,180,0.12)', borderWidth: 1, fill: false },
      { label: '10–90 % band', data: points(g, p.q90), borderColor: 'rgba(31,119,180,0.25)', backgroundColor: 'rgba(31,119,180,0.15)', borderWidth: 1, fill: '-1' },
      { label: 'best', data: points(g, p.best), borderColor: '#d62728', backgroundColor: '#d62728' },
      { label: 'mean', data: points(g, p.mean), borderColor: '#1f77b4', backgroundColor: '#1f77b4' },
      { label: 'best system fitness', data: points(g, p.best_system), borderColor: '#ff7f0e', backgroundColor: '#ff7f0e', borderDash: [5, 3] },
      { label: 'mean system fitness', data: points(g, p.mean_system), borderColor: '#17becf', backgroundColor: '#17becf', borderDash: [5, 3] }
    ];
  }

  function sizeDatasets(p) {
    var g = p.generation;
    return [
      { label: 'population size', data: points(g, p.size), borderColor: '#2ca02c', backgroundColor: '#2ca02c' },
      { label: 'best: hidden neurons', data: points(g, p.best_hidden), borderColor: '#9467bd', backgroundColor: '#9467bd' },
      { label: 'best: synapses', data: points(g, p.best_synapses), borderColor: '#8c564b', backgroundColor: '#8c564b' }
    ];
  }

  function throughputDatasets(t) {
    return [
      { label: 'evaluations/s', data: points(t.wall_s, t.evaluations_per_s), borderColor: '#1f77b4', backgroundColor: '#1f77b4', yAxisID: 'y' },
      { label: 'workers', data: points(t.wall_s, t.workers), borderColor: '#d62728', backgroundColor: '#d62728', yAxisID: 'y1', stepped: true }
    ];
  }

  var GEN_AXIS = { x: { type: 'linear', ticks: { precision: 0 }, title: { display: true, text: 'generation' } } };

  function table(headers, rows, numeric) {
    var head = el('tr', null, headers.map(function (h, i) { return el('th', { text: h, class: numeric && numeric[i] ? 'num' : '' }); }));
    var body = rows.map(function (r) {
      return el('tr', null, r.map(function (c, i) {
        return c instanceof Node ? el('td', null, [c]) : el('td', { text: c, class: numeric && numeric[i] ? 'num' : '' });
      }));
    });
    return el('table', null, [el('thead', null, [head]), el('tbody', null, body)]);
  }

  function runFacts(run) {
    var b = run.budget || {};
    var budget = [];
    if (b.generations !== undefined) budget.push(b.generations + ' generations');
    if (b.evaluations !== undefined) budget.push(b.evaluations + ' evaluations');
    if (b.time_s !== undefined) budget.push(duration(b.time_s) + ' per session');
    var facts = [
      ['run', run.run_id], ['state', run.state], ['experiment', run.experiment_path], ['seed', run.seed],
      ['generations done', run.generations_done], ['budget', budget.join(', ') || 'none'],
      ['evaluations', run.evaluations], ['evaluation time', duration(run.wall_time_s)],
      ['workers (recorded)', run.workers]
    ];
    return el('div', { class: 'facts' }, facts.map(function (f) {
      return el('div', null, [el('b', { text: f[0] }), document.createTextNode(String(f[1]))]);
    }));
  }

  function ledgerTable(ledger) {
    var rows = [['evaluations (tasks)', String(ledger.evaluations)]];
    Object.keys(ledger.events || {}).sort().forEach(function (k) { rows.push([k, String(ledger.events[k])]); });
    return table(['counter', 'count'], rows, [false, true]);
  }

  function eventsTable(events) {
    return table(['time (UTC)', 'generation', 'event', 'text'], (events || []).map(function (e) {
      return [e.time, String(e.generation), e.kind, e.text];
    }), [false, true, false, false]);
  }

  function bestSection(best, replayData) {
    var sec = el('section', { id: 'best' }, [el('h2', { text: 'Best controller' })]);
    if (!best) { sec.appendChild(el('p', { class: 'muted', text: 'No generation evaluated yet.' })); return sec; }
    var s = best.size;
    sec.appendChild(el('p', { text: 'Generation ' + best.generation + ': ' + best.members + ', fitness ' + fmt(best.fitness, 6) +
      ' over ' + best.trials + ' trial(s). Size: ' + s.thesis_neurons + ' neurons as the thesis counts (' + s.used_inputs +
      ' used inputs + ' + s.hidden + ' hidden + ' + s.outputs + ' outputs), ' + s.hidden_and_outputs + ' hidden + outputs, ' +
      s.synapses + ' synapses.' }));
    var sp = best.speed;
    if (sp.error) {
      sec.appendChild(el('h3', { text: 'isee speed: not applicable (' + sp.error + ')' }));
    } else {
      sec.appendChild(el('h3', { text: 'isee speed: ' + fmt(sp.mean_cm_s, 4) + ' cm/s (min ' + fmt(sp.min_cm_s, 4) + ', max ' +
        fmt(sp.max_cm_s, 4) + '), ' + sp.reached + ' of ' + sp.runs.length + ' runs covered 1 m' }));
      sec.appendChild(table(['seed', 'speed cm/s', 'covered 1 m', 'drift deg/m', 'status'], sp.runs.map(function (r) {
        return [String(r.seed), fmt(r.speed_cm_s, 4), r.reached ? 'yes' : 'no', fmt(r.drift_deg_per_m, 3), r.status];
      }), [true, true, false, true, false]));
    }
    var g = best.gait;
    if (g.error) {
      sec.appendChild(el('h3', { text: 'isee gait: not applicable (' + g.error + ')' }));
    } else {
      var verdict = el('span', { class: g.pass ? 'pass' : 'fail', text: g.pass ? 'a gait: every check passed' : 'NOT a gait: a check failed' });
      sec.appendChild(el('h3', null, [document.createTextNode('isee gait: '), verdict]));
      sec.appendChild(table(['seed', 'status', 'stride Hz', 'trunk cm/s', 'min height m', 'slip ratio', 'problems'], g.runs.map(function (r) {
        return [String(r.seed), r.status, fmt(r.stride_hz, 3), fmt(r.trunk_speed_cm_s, 3), fmt(r.min_height_m, 3), fmt(r.slip_ratio, 2),
          r.problems.length ? r.problems.join('; ') : 'none'];
      }), [true, false, true, true, true, true, false]));
      var st = g.step;
      sec.appendChild(el('p', { text: 'Physics step halved (' + st.substeps + ' → ' + (2 * st.substeps) + ' substeps): ' +
        fmt(st.speed_cm_s, 4) + ' → ' + fmt(st.halved_speed_cm_s, 4) + ' cm/s (' + (st.change === null ? '–' : (100 * st.change).toFixed(1) + ' %') +
        ', limit 5 %): ' + (st.ok ? 'ok' : 'FAIL') }));
    }
    if (best.robust) {
      sec.appendChild(el('h3', { text: 'isee robust: mean speed over motor strength (batteries) and ground friction, ' +
        best.robust.runs + ' run(s) per cell, the same seeds in every cell' }));
      var map = el('div', { class: 'robust-map', id: 'robust-map' });
      map.innerHTML = best.robust.svg;  // drawn by isee (svg_heat_map.cpp), every text escaped
      sec.appendChild(map);
    }
    if (replayData && replayData.network && replayData.network.svg) {
      sec.appendChild(el('h3', { text: 'Network (thesis Fig. 2.2 colours: input red, hidden blue, output green; excitatory synapses red, inhibitory blue)' }));
      var drawing = el('div', { class: 'network-drawing' });
      drawing.innerHTML = replayData.network.svg;
      sec.appendChild(drawing);
    }
    return sec;
  }

  function View(root, data, options) {
    this.root = root;
    this.options = options || {};
    this.charts = {};
    this.build(data);
  }

  View.prototype.build = function (data) {
    var root = this.root;
    root.innerHTML = '';
    var run = data.run;
    this.header = el('header', null, [
      el('h1', { text: (this.options.heading || 'Run ') + run.run_id }),
      el('p', { class: 'subtitle', text: run.experiment_path + ' · seed ' + run.seed })
    ]);
    root.appendChild(this.header);
    this.facts = runFacts(run);
    root.appendChild(this.facts);
    if (this.options.before) root.appendChild(this.options.before);

    var self = this;
    var evo = el('section', { id: 'evolution' }, [el('h2', { text: 'Evolution, per population' })]);
    root.appendChild(evo);
    (data.populations || []).forEach(function (p) {
      evo.appendChild(el('h3', { text: p.name }));
      var row = el('div', { class: 'chart-row' });
      var f = el('div', { class: 'chart-box', 'data-chart': 'fitness:' + p.name });
      var z = el('div', { class: 'chart-box', 'data-chart': 'size:' + p.name });
      row.appendChild(f); row.appendChild(z); evo.appendChild(row);
      self.charts['fitness:' + p.name] = lineChart(f, { name: 'fitness:' + p.name, title: p.name + ': fitness (best, mean, 10–90 % band, system fitness)', datasets: fitnessDatasets(p), scales: GEN_AXIS });
      self.charts['size:' + p.name] = lineChart(z, { name: 'size:' + p.name, title: p.name + ': population size and the best\'s size', datasets: sizeDatasets(p), scales: GEN_AXIS });
    });

    var thr = el('section', { id: 'throughput' }, [el('h2', { text: 'Throughput and workers' })]);
    var row = el('div', { class: 'chart-row' });
    var tb = el('div', { class: 'chart-box', 'data-chart': 'throughput' });
    row.appendChild(tb);
    var ledgerBox = el('div', null, [el('h3', { text: 'Ledger' })]);
    this.ledger = ledgerTable(data.ledger);
    ledgerBox.appendChild(this.ledger);
    row.appendChild(ledgerBox);
    thr.appendChild(row);
    root.appendChild(thr);
    this.charts.throughput = lineChart(tb, {
      name: 'throughput', title: 'evaluations/s and workers over evaluation time', datasets: throughputDatasets(data.throughput),
      scales: { x: { type: 'linear', title: { display: true, text: 'evaluation time (s)' } },
                y: { title: { display: true, text: 'evaluations/s' }, beginAtZero: true },
                y1: { position: 'right', beginAtZero: true, ticks: { precision: 0 }, grid: { drawOnChartArea: false }, title: { display: true, text: 'workers' } } }
    });
    if (this.options.after) root.appendChild(this.options.after);
    if (data.best !== undefined) root.appendChild(bestSection(data.best, this.options.replay));
    if (this.options.replay) {
      var rs = el('section', { id: 'replay-section' }, [el('h2', { text: '3-D replay of the best controller' })]);
      var mount = el('div', { class: 'embedded-replay' });
      rs.appendChild(mount);
      root.appendChild(rs);
      window.IseeReplay.mount(mount, this.options.replay, { header: false, autoplay: false });
    }
    var ev = el('section', { id: 'events' }, [el('h2', { text: 'Recent events' })]);
    this.events = eventsTable(data.events);
    ev.appendChild(this.events);
    root.appendChild(ev);
    var ex = el('section', { id: 'experiment' }, [el('h2', { text: 'Experiment (as recorded in the run)' }),
      el('pre', { class: 'experiment', text: data.experiment_yaml || '' })]);
    root.appendChild(ex);
  };

  // New data of the same run: charts and tables change in place.
  View.prototype.update = function (data) {
    var self = this;
    var names = (data.populations || []).map(function (p) { return p.name; });
    var known = names.every(function (n) { return self.charts['fitness:' + n]; });
    if (!known) return this.build(data);
    (data.populations || []).forEach(function (p) {
      var f = self.charts['fitness:' + p.name], z = self.charts['size:' + p.name];
      fitnessDatasets(p).forEach(function (d, i) { f.data.datasets[i].data = d.data; });
      sizeDatasets(p).forEach(function (d, i) { z.data.datasets[i].data = d.data; });
      f.update('none'); z.update('none');
    });
    var t = this.charts.throughput;
    throughputDatasets(data.throughput).forEach(function (d, i) { t.data.datasets[i].data = d.data; });
    t.update('none');
    var facts = runFacts(data.run);
    this.facts.replaceWith(facts); this.facts = facts;
    var ledger = ledgerTable(data.ledger);
    this.ledger.replaceWith(ledger); this.ledger = ledger;
    var events = eventsTable(data.events);
    this.events.replaceWith(events); this.events = events;
  };

  // For tests: chart name -> number of points of its first solid dataset.
  View.prototype.summary = function () {
    var out = {};
    var charts = this.charts;
    Object.keys(charts).forEach(function (k) {
      var ds = charts[k].data.datasets;
      out[k] = { datasets: ds.length, points: ds[ds.length > 2 ? 2 : 0].data.length };
    });
    return out;
  };

  window.IseeRunView = {
    render: function (root, data, options) { return new View(root, data, options); },
    table: table, el: el, fmt: fmt
  };

  function start() {
    var node = document.getElementById('isee-report-data');
    if (!node) return;
    try {
      var data = JSON.parse(node.textContent);
      var replayNode = document.getElementById('isee-replay-data');
      var replay = replayNode ? JSON.parse(replayNode.textContent) : null;
      var view = new View(document.getElementById('report'), data, { heading: 'Run ', replay: replay });
      window.IseeReport = { view: view, summary: function () { return view.summary(); } };
      document.body.dataset.iseeReportReady = '1';
    } catch (e) {
      if (window.IseeErrors) window.IseeErrors.report('report: ' + (e && e.stack ? e.stack : e));
      throw e;
    }
  }
  if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', start);
  else start();
})();
