"""The JSON Schemas of docs/schema, loaded once, with their cross-file $refs resolved locally."""
import json
from pathlib import Path

import jsonschema

REPO = Path(__file__).resolve().parents[2]
SCHEMA_DIR = REPO / "docs" / "schema"


def _load_all():
    schemas = {}
    for path in sorted(SCHEMA_DIR.glob("*.schema.json")):
        schema = json.loads(path.read_text())
        assert schema.get("$id") == path.name, f"{path.name}: $id must be the file name, for $ref between files"
        schemas[path.name] = schema
    return schemas


SCHEMAS = _load_all()


def validator(name):
    """A Draft 2020-12 validator of docs/schema/NAME that resolves references to the other files offline."""
    schema = SCHEMAS[name]
    resolver = jsonschema.RefResolver(base_uri=name, referrer=schema, store=dict(SCHEMAS))
    return jsonschema.Draft202012Validator(schema, resolver=resolver)


def errors(name, document):
    """Every violation of schema NAME by `document`, one line each (empty: valid)."""
    return [f"{'/'.join(map(str, e.absolute_path)) or '(top)'}: {e.message}"
            for e in validator(name).iter_errors(document)]
