// A WebGL2-shaped object that records every call, to prove that a check made none.
export function recordingContext({ lost = false } = {}) {
  const calls = [];
  const gl = new Proxy(
    { RGBA32F: 0x8814, createVertexArray() {}, getParameter() {}, isContextLost: () => lost },
    {
      get(target, key) {
        if (key === 'isContextLost' || typeof target[key] !== 'function') return target[key];
        return () => calls.push(key);
      },
    },
  );
  return { gl, calls };
}
