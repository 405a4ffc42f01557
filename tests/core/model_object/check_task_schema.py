#!/usr/bin/env python3
"""Checks docs/task.schema.json against task files: the sample tasks and the corpus's valid files
must pass; the corpus's files with a defect a schema can express must fail."""
import json
import pathlib
import sys

try:
    import jsonschema
except ImportError:
    print("jsonschema is not installed: skipped")
    sys.exit(77)

SHOULD_FAIL = [
    "wrong_type.json", "not_integer.json", "nan_string.json", "bool_for_number.json", "short_vector.json",
    "negative_step.json", "zero_via_points.json", "problem_4.json", "unknown_field.json", "missing_field.json",
    "missing_section.json", "unknown_force_model.json", "unknown_shape.json", "wrong_format.json",
    "newer_version.json", "region_in_wrong_problem.json", "rpy_out_of_range.json", "top_level_array.json",
]
SHOULD_PASS = ["valid_minimal.json", "closed_mesh.json", "missing_mesh.json", "open_mesh_without_mass.json"]


def main():
    schema = json.loads(pathlib.Path(sys.argv[1]).read_text(encoding="utf-8"))
    jsonschema.Draft202012Validator.check_schema(schema)
    validator = jsonschema.Draft202012Validator(schema)
    samples, corpus = pathlib.Path(sys.argv[2]), pathlib.Path(sys.argv[3])
    failures = []
    for path in sorted(samples.glob("*.json")) + [corpus / n for n in SHOULD_PASS]:
        errors = list(validator.iter_errors(json.loads(path.read_text(encoding="utf-8"))))
        if errors:
            failures.append(f"{path.name}: rejected: {errors[0].message}")
    for name in SHOULD_FAIL:
        if validator.is_valid(json.loads((corpus / name).read_text(encoding="utf-8"))):
            failures.append(f"{name}: accepted, but it has a defect the schema describes")
    for f in failures:
        print(f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
