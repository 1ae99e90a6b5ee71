// No module-preload polyfill: it needs a DOM, and the test runs the bundle in Node.
export default { logLevel: 'warn', build: { modulePreload: { polyfill: false } } };
