// Validates graph files against the graph JSON Schema with Ajv (an implementation independent of
// cohort). Usage: node check_schema.mjs SCHEMA --good FILE... --bad FILE...
// Exits 0 when every --good file validates and every --bad file is rejected.
import fs from 'node:fs';
import Ajv2020 from 'ajv/dist/2020.js';
import yaml from 'js-yaml';

const args = process.argv.slice(2);
const schema = JSON.parse(fs.readFileSync(args.shift(), 'utf8'));
const ajv = new Ajv2020({ allErrors: true, strict: true, allowUnionTypes: true });
const validate = ajv.compile(schema);
let mode = null, failures = 0, checked = 0;
for (const a of args) {
  if (a === '--good' || a === '--bad') { mode = a; continue; }
  const doc = yaml.load(fs.readFileSync(a, 'utf8'));
  const ok = validate(doc);
  checked++;
  if (mode === '--good' && !ok) {
    failures++;
    console.error(`${a}: should validate: ${ajv.errorsText(validate.errors)}`);
  } else if (mode === '--bad' && ok) {
    failures++;
    console.error(`${a}: should be rejected by the schema`);
  }
}
console.log(`${checked - failures} passed, ${failures} failed`);
process.exit(failures ? 1 : 0);
