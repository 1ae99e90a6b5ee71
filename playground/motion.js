// z while playing: the z it had when play began (or when z or the speed was last set)
// plus speed × the time since, rounded to Z_STEP. Counting from that start, and not adding
// a rounded step each frame, keeps a slow speed moving and the URL free of float dust
// such as z=8.32100000000003.
import { tidy } from './view.js';

/** z is kept to this step while playing: far below what a frame moves at any useful speed. */
export const Z_STEP = 1e-4;

/** @param {[number, number]} zRange the allowed z */
export function createMotion(zRange) {
  let start = null; // { z, speed, at } while playing

  return {
    /**
     * The z to show at time `now` (ms), for settings { z, speed, play }; restarts the count
     * when z or the speed was changed from outside.
     */
    zAt({ z, speed, play }, now) {
      if (!play) {
        start = null;
        return z;
      }
      if (!start || start.speed !== speed || start.shown !== z) start = { z, speed, at: now, shown: z };
      const next = tidy(Math.min(Math.max(start.z + (speed * (now - start.at)) / 1000, zRange[0]), zRange[1]), Z_STEP);
      start.shown = next;
      return next;
    },
  };
}
