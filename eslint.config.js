// Lint for real problems (the recommended rules: undefined names, unused variables,
// unreachable code), not for style: formatting is .editorconfig's business.
import js from '@eslint/js';
import globals from 'globals';

export default [
  { ignores: ['dist/', 'src/generated/', 'test/output/', 'playground/dist/', 'bench/results/', '**/node_modules/'] },
  js.configs.recommended,
  {
    languageOptions: {
      ecmaVersion: 'latest',
      sourceType: 'module',
      globals: { ...globals.browser, ...globals.node },
    },
    rules: {
      'no-unused-vars': ['error', { argsIgnorePattern: '^_', caughtErrors: 'none', ignoreRestSiblings: true }],
      // Tests match aligned text (numbered source lines); literal spaces read better there.
      'no-regex-spaces': 'off',
    },
  },
];
