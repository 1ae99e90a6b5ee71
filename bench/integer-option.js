// The bench scripts' numeric command-line options: `--name N`, a positive integer.

/**
 * The positive integer after `flag` in the command line, or `fallback` without the flag.
 * @param {string} flag e.g. '--rounds'
 * @param {number} fallback
 */
export function integerOption(flag, fallback) {
  const at = process.argv.indexOf(flag);
  const value = at > 0 ? Number(process.argv[at + 1]) : fallback;
  if (!Number.isInteger(value) || value < 1) throw new Error(`${flag} must be a positive integer, got ${process.argv[at + 1]}`);
  return value;
}
