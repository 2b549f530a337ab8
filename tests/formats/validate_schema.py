"""Validates JSON documents against spec/benchlog.schema.json (JSON Schema 2020-12).

usage: validate_schema.py SCHEMA FILE...   exit 0 all valid, 1 some invalid, 77 no jsonschema module
"""
import json
import sys

try:
    import jsonschema
except ImportError:
    sys.exit(77)

schema = json.load(open(sys.argv[1]))
jsonschema.Draft202012Validator.check_schema(schema)
validator = jsonschema.Draft202012Validator(schema)
bad = 0
for name in sys.argv[2:]:
    with open(name, encoding="utf-8") as f:
        document = json.load(f)
    for error in validator.iter_errors(document):
        bad += 1
        print(f"{name}: {'/'.join(str(p) for p in error.absolute_path)}: {error.message[:300]}")
        break
print(f"{len(sys.argv) - 2} documents, {bad} invalid")
sys.exit(1 if bad else 0)
