// isee page error capture. Runs before every other script of the page: each script error
// (uncaught exceptions, unhandled promise rejections, console.error, failed resource loads) becomes
// one line of <pre id="isee-errors">, which is empty when there is none. Tests read that element;
// people see it as a red box at the bottom of the page. Other scripts report their own problems with
// window.IseeErrors.report(message).
// (Inlined into <script> without escaping: this file must never contain a closing script tag.)
(function () {
  'use strict';
  if (window.IseeErrors) return;  // a report page may inline this file more than once
  var lines = [];
  var element = null;

  function oneLine(text) {
    return String(text).replace(/\s*[\r\n]+\s*/g, ' | ').trim() || '(empty error message)';
  }

  // Finds or creates the element (once there is a body) and writes every line into it.
  function attach() {
    if (!element || !element.isConnected) {
      element = document.getElementById('isee-errors');
      if (!element && document.body) {
        element = document.createElement('pre');
        element.id = 'isee-errors';
        element.setAttribute('aria-live', 'polite');
        document.body.appendChild(element);
      }
    }
    if (element) element.textContent = lines.join('\n');
    return element;
  }

  function report(message) {
    lines.push(oneLine(message));
    attach();
  }

  function describe(value) {
    if (value instanceof Error) return (value.name || 'Error') + ': ' + value.message;
    if (typeof value === 'string') return value;
    try {
      var json = JSON.stringify(value);
      if (json !== undefined) return json;
    } catch (e) { /* fall through */ }
    return String(value);
  }

  function where(file, line, column) {
    if (!line) return '';
    var name = file ? String(file).replace(/^.*\//, '').replace(/[?#].*$/, '') : '';
    return ' (' + (name ? name + ':' : 'line ') + line + (column ? ':' + column : '') + ')';
  }

  window.addEventListener('error', function (event) {
    var target = event.target;
    if (target && target !== window && target.nodeType === 1) {
      var url = target.src || target.href || '';
      report('failed to load <' + target.tagName.toLowerCase() + '>' + (url ? ' ' + url : ''));
      return;
    }
    var text = event.message || (event.error ? describe(event.error) : 'script error');
    report(text + where(event.filename, event.lineno, event.colno));
  }, true);

  window.addEventListener('unhandledrejection', function (event) {
    report('unhandled promise rejection: ' + describe(event.reason));
  });

  if (window.console && typeof window.console.error === 'function') {
    var original = window.console.error;
    window.console.error = function () {
      var parts = [];
      for (var i = 0; i < arguments.length; i++) parts.push(describe(arguments[i]));
      report('console.error: ' + parts.join(' '));
      return original.apply(this, arguments);
    };
  }

  window.IseeErrors = {
    report: report,
    lines: function () { return lines.slice(); }
  };

  if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', attach);
  else attach();
  window.addEventListener('load', attach);
})();
