// @ts-check
// The benchmark scripts' reader of `--name value` options (one place, not a copy in each).

/**
 * The value after `name` among `args` (the process's own arguments by default),
 * undefined when `name` is absent.
 * @param {string} name
 * @param {readonly string[]} [args]
 * @returns {string | undefined}
 */
export function argValue(name, args = process.argv.slice(2)) {
  const i = args.indexOf(name);
  return i >= 0 ? args[i + 1] : undefined;
}
