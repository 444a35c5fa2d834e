#!/usr/bin/python3
"""The scene schema (schemas/scene.schema.json) checked with a real JSON Schema validator,
python3-jsonschema (Debian), not a subset written for the test: the schema itself must be a
valid 2020-12 schema; every example scene (examples/scenes/, examples/gallery/ and the ```json
blocks of docs/scene-format.md) must validate; every document of tests/scene/schema_cases.json
under "invalid" must be refused (the loader refuses them too: scene_schema_test.cpp).

Usage: check_schema.py SOURCE_DIR. Exit 0 when all hold, 1 otherwise (each failure printed).
"""
import json
import pathlib
import sys

try:
    import jsonschema
except ImportError:
    print("check_schema.py: needs python3-jsonschema (apt-get install python3-jsonschema)")
    sys.exit(1)


def docs_blocks(doc):
    blocks, at = [], 0
    while True:
        at = doc.find("```json\n", at)
        if at < 0:
            return blocks
        end = doc.find("```", at + 8)
        blocks.append((f"docs/scene-format.md block at {at}", doc[at + 8:end]))
        at = end + 3


def main():
    root = pathlib.Path(sys.argv[1])
    schema = json.loads((root / "schemas/scene.schema.json").read_text())
    validator_class = jsonschema.validators.validator_for(schema)
    validator_class.check_schema(schema)
    validator = validator_class(schema)
    examples = [(str(p.relative_to(root)), p.read_text())
                for folder in ("examples/scenes", "examples/gallery")
                for p in sorted((root / folder).glob("*.json"))]
    examples += docs_blocks((root / "docs/scene-format.md").read_text())
    cases = json.loads((root / "tests/scene/schema_cases.json").read_text())
    failures = []
    for name, text in examples:
        for error in validator.iter_errors(json.loads(text)):
            failures.append(f"{name}: refused by the schema: {error.json_path}: {error.message}")
    for document in cases["invalid"]:
        if validator.is_valid(document):
            failures.append(f"accepted by the schema, refused by the loader: {json.dumps(document)}")
    for failure in failures:
        print(failure)
    print(f"{len(examples)} examples valid, {len(cases['invalid'])} invalid documents refused"
          if not failures else f"{len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
