// isee dashboard: polls /api/state (the dashboard process's view of evosun's STATUS and of
// run.db) and keeps the page current: live facts, the workers, the ledger, the curves of the run
// (IseeRunView from report.js) and a button that opens the 3-D replay of the current best.
// (Inlined into <script>: this file must never contain a closing script tag.)
(function () {
  'use strict';
  var V = window.IseeRunView;
  var view = null, live = null, workers = null, ledger = null, note = null, dot = null;
  var polls = 0, failures = 0;

  function liveSection() {
    var el = V.el;
    dot = el('span', { class: 'live-dot' });
    note = el('span', { class: 'muted', text: 'connecting…' });
    live = el('div', { class: 'facts' });
    workers = el('div');
    ledger = el('div');
    var button = el('button', { class: 'action', id: 'replay-best', text: 'Replay the current best in 3-D' });
    button.addEventListener('click', function () { window.open('replay', '_blank'); });
    return el('section', { id: 'live' }, [
      el('h2', null, [dot, document.createTextNode('Live')]), note, live,
      el('p', null, [button, document.createTextNode(' '), el('span', { class: 'muted', text: 'opens the best controller of the last generation, simulated now' })]),
      el('div', { class: 'chart-row' }, [el('div', null, [el('h3', { text: 'Workers' }), workers]), el('div', null, [el('h3', { text: 'Ledger' }), ledger])])
    ]);
  }

  function showStatus(state) {
    var el = V.el, fmt = V.fmt;
    var s = state.status;
    dot.className = 'live-dot' + (s ? ' on' : '');
    note.textContent = s ? 'evosun at ' + state.server + ' answers; updated ' + new Date().toLocaleTimeString() + ' (poll ' + state.polls + ')'
      : 'evosun at ' + state.server + ' does not answer: ' + (state.status_error || '?');
    if (!s) return;
    document.body.dataset.generation = String(s.generation);
    var facts = [['generation', s.generation], ['paused', s.paused ? 'yes' : 'no'], ['evaluations', s.evaluations],
      ['evaluations/s', fmt(s.evaluations_per_s, 4)], ['best so far', fmt(s.best_so_far, 6)], ['workers', (s.workers || []).length]];
    live.replaceChildren.apply(live, facts.map(function (f) {
      return el('div', null, [el('b', { text: f[0] }), document.createTextNode(String(f[1]))]);
    }));
    var rows = (s.workers || []).map(function (w) {
      return [w.id, w.host || '–', fmt(w.tasks_per_s, 3), fmt(w.silent_s, 2) + ' s ago', w.state, String(w.capacity), String(w.leased), String(w.results)];
    });
    workers.replaceChildren(V.table(['id', 'host', 'tasks/s', 'last heard', 'state', 'capacity', 'leased', 'results'], rows,
      [false, false, true, true, false, true, true, true]));
    var l = s.ledger || {};
    ledger.replaceChildren(V.table(['counter', 'count'], Object.keys(l).sort().map(function (k) { return [k, String(l[k])]; }), [false, true]));
  }

  function apply(state) {
    var root = document.getElementById('report');
    if (!view && state.history) {
      root.innerHTML = '';
      view = V.render(root, state.history, { heading: 'Live run ', before: liveSection() });
    } else if (view && state.history) {
      view.update(state.history);
    } else if (!view && !live) {
      root.innerHTML = '';
      root.appendChild(liveSection());
      root.appendChild(V.el('p', { class: 'muted', text: state.history_error || 'no run history yet' }));
    }
    showStatus(state);
    polls += 1;
    window.IseeDashboard.polls = polls;
    window.IseeDashboard.state = state;
    document.body.dataset.iseeReady = '1';
  }

  function tick() {
    fetch('api/state', { cache: 'no-store' }).then(function (r) {
      if (!r.ok) throw new Error('HTTP ' + r.status);
      return r.json();
    }).then(function (state) {
      failures = 0;
      apply(state);
    }).catch(function (e) {
      failures += 1;
      if (note) note.textContent = 'the dashboard process does not answer (' + e.message + '); retrying';
      if (dot) dot.className = 'live-dot';
    }).then(function () { setTimeout(tick, failures ? 3000 : 1000); });
  }

  window.IseeDashboard = { polls: 0, state: null, summary: function () { return view ? view.summary() : {}; } };
  if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', tick);
  else tick();
})();
