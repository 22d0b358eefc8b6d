/**
 * For the unit tests: the core's parameter schema as `physmorph params` writes it
 * (tests/fixtures/parameter_schema.json, which core/tests/cli.rs keeps equal to the core's),
 * and the panel's parameters over it, as the page binds them to the wasm's copy.
 */

import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { bind, flatten, type Schema } from './params';

const file = fileURLToPath(new URL('../../tests/fixtures/parameter_schema.json', import.meta.url));

export const SCHEMA = JSON.parse(readFileSync(file, 'utf8')) as Schema;
export const GROUPS = bind(SCHEMA);
export const PARAMS = flatten(GROUPS);
