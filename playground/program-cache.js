// The compiled programs of one context, by their sources: switching back to a function
// costs no second compile (on SwiftShader one can take seconds), and an export keeps its
// programs while the live view moves on. The least recently used beyond CAPACITY go,
// unless something holds them.
import { createProgramFromSources } from '../src/index.js';

const CAPACITY = 12;

/**
 * @typedef {object} CachedProgram
 * @property {WebGLProgram} program
 * @property {string} name
 * @property {boolean} fresh true until its first use: it has not been drawn with yet
 * @property {(name: string) => WebGLUniformLocation | null} uniform
 */

/** @param {WebGL2RenderingContext} gl */
export function createProgramCache(gl) {
  const entries = new Map(); // key -> { entry, holds }

  const evict = () => {
    for (const [key, slot] of entries) {
      if (entries.size <= CAPACITY) return;
      if (slot.holds > 0) continue;
      gl.deleteProgram(slot.entry.program);
      entries.delete(key);
    }
  };

  return {
    /**
     * The program of these sources, compiled and linked the first time.
     * @param {{ vertex: string, fragment: string, name: string }} sources
     * @returns {CachedProgram}
     * @throws {import('../src/index.js').CellularError} naming the stage and the failing lines
     */
    get(sources) {
      const key = sources.vertex + '\0' + sources.fragment;
      let slot = entries.get(key);
      if (slot) {
        entries.delete(key); // re-inserted last: most recently used
      } else {
        const program = createProgramFromSources(gl, sources);
        const locations = new Map();
        const uniform = (name) => {
          if (!locations.has(name)) locations.set(name, gl.getUniformLocation(program, name));
          return locations.get(name);
        };
        slot = { entry: { program, name: sources.name, fresh: true, uniform }, holds: 0 };
      }
      entries.set(key, slot);
      evict();
      return slot.entry;
    },
    /** Keeps `entry` from eviction until released (an export's programs). */
    hold(entry) {
      for (const slot of entries.values()) if (slot.entry === entry) slot.holds++;
    },
    release(entry) {
      for (const slot of entries.values()) if (slot.entry === entry) slot.holds = Math.max(0, slot.holds - 1);
      evict();
    },
    /** Forgets every program: after a context loss they are gone. */
    clear() {
      entries.clear();
    },
  };
}
