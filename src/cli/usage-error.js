// A mistake in the command's arguments: reported with exit code 2 and a pointer to --help.
export class UsageError extends Error {}
