#!/usr/bin/env node
// The command line of ../shared/CONTRACT.md section 2; the code is web/cli/main.ts,
// compiled to dist/ by `npm run build`.
import { main } from '../dist/cli/main.js';

process.exitCode = await main(process.argv.slice(2));
