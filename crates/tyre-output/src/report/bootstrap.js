// Bootstrap of the 3D view (a classic script, so it also reports errors of module loading):
// records errors in #status, makes blob URLs of the inlined modules, an import map naming
// them, and starts the viewer module.
(function () {
  'use strict';
  var status = document.getElementById('status');
  var errors = 0;
  function fail(message) {
    errors += 1;
    status.dataset.errors = String(errors);
    status.className = 'status error';
    status.textContent = 'error: ' + message;
  }
  window.tyreViewerFail = fail;
  window.addEventListener('error', function (e) {
    fail((e && e.message) || 'script error');
  });
  window.addEventListener('unhandledrejection', function (e) {
    var r = e && e.reason;
    fail('unhandled rejection: ' + ((r && r.message) || String(r)));
  });
  // Console errors count too (the browser test wants none).
  var consoleError = console.error;
  console.error = function () {
    var n = Number(status.dataset.consoleErrors || '0') + 1;
    status.dataset.consoleErrors = String(n);
    return consoleError.apply(console, arguments);
  };
  try {
    var map = { imports: {} };
    var modules = document.querySelectorAll('script[type="text/x-vendored-module"]');
    for (var i = 0; i < modules.length; i++) {
      var blob = new Blob([modules[i].textContent], { type: 'text/javascript' });
      map.imports[modules[i].dataset.specifier] = URL.createObjectURL(blob);
    }
    var importmap = document.createElement('script');
    importmap.type = 'importmap';
    importmap.textContent = JSON.stringify(map);
    document.head.appendChild(importmap);
    var main = document.createElement('script');
    main.type = 'module';
    main.textContent = document.getElementById('viewer-main').textContent;
    document.body.appendChild(main);
  } catch (e) {
    fail(e.message || String(e));
  }
})();
