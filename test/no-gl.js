// What the package "gl" resolves to in the unit project (see vitest.config.js): a unit test
// that reaches for headless-gl fails here, and says where the file belongs.
export default function createGL() {
  throw new Error('a unit test asked for headless-gl: list its file under gl in vitest.config.js');
}
