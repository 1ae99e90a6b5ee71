// The frame time: the mean interval between frames that each drew a changed view, one
// right after the other (playing, dragging). A frame that draws nothing ends the run, and
// the readout says "still"; so a slow frame is timed as it is, however long it takes.

/** The most intervals the mean is taken over: the latest ones. */
export const KEPT_INTERVALS = 10;

export function createFrameClock() {
  let last = null; // the time of the previous frame, if it drew
  let intervals = [];

  return {
    /** A frame at time `now` (ms) drew a changed view. */
    drew(now) {
      if (last !== null) {
        intervals.push(now - last);
        if (intervals.length > KEPT_INTERVALS) intervals.shift();
      }
      last = now;
    },
    /** A frame drew nothing new: the run of frames is over. */
    idle() {
      last = null;
      intervals = [];
    },
    /** The mean interval in ms, or null when still (no two drawing frames in a row). */
    get ms() {
      return intervals.length ? intervals.reduce((sum, t) => sum + t, 0) / intervals.length : null;
    },
  };
}
