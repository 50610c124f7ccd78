"""Validates JSON files against a JSON Schema with the jsonschema package (Debian's
python3-jsonschema). Usage: validate_schema.py SCHEMA FILE...; exit 1 on the first error."""
import json
import sys

import jsonschema

schema = json.load(open(sys.argv[1]))
jsonschema.Draft7Validator.check_schema(schema)
validator = jsonschema.Draft7Validator(schema)
for path in sys.argv[2:]:
    errors = sorted(validator.iter_errors(json.load(open(path))), key=str)
    if errors:
        print(f"{path}: {errors[0].json_path}: {errors[0].message}")
        sys.exit(1)
print(f"{len(sys.argv) - 2} valid")
