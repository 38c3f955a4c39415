"""A validator for the subset of JSON Schema (draft 2020-12) that docs/schema/*.json use: type,
enum, properties, required, additionalProperties, items, minItems, maxItems, minimum and $ref
into $defs (title, description, $schema annotate). python3-jsonschema is not a Debian 12
dependency of the project, and this subset is small enough to check by hand; a keyword outside
it is an error, so a schema cannot silently rely on one the validator ignores."""
import numbers

ANNOTATIONS = {"title", "description", "$schema", "$id", "$defs"}
KEYWORDS = {"type", "enum", "properties", "required", "additionalProperties", "items", "minItems", "maxItems",
            "minimum", "$ref"} | ANNOTATIONS


def _is_type(value, name):
    if name == "null":
        return value is None
    if name == "boolean":
        return isinstance(value, bool)
    if name == "integer":
        return isinstance(value, numbers.Integral) and not isinstance(value, bool)
    if name == "number":
        return isinstance(value, numbers.Real) and not isinstance(value, bool)
    if name == "string":
        return isinstance(value, str)
    if name == "array":
        return isinstance(value, list)
    if name == "object":
        return isinstance(value, dict)
    raise ValueError(f"unknown type {name!r} in the schema")


def validate(document, schema):
    """Raises ValueError naming the JSON path of the first value the schema rejects."""
    _check(document, schema, schema, "$")


def _check(value, schema, root, path):
    unknown = set(schema) - KEYWORDS
    if unknown:
        raise ValueError(f"schema at {path} uses keywords outside the supported subset: {sorted(unknown)}")
    if "$ref" in schema:
        ref = schema["$ref"]
        if not ref.startswith("#/$defs/"):
            raise ValueError(f"schema at {path}: only #/$defs/ references are supported, not {ref}")
        _check(value, root["$defs"][ref[len("#/$defs/"):]], root, path)
    if "type" in schema:
        types = schema["type"] if isinstance(schema["type"], list) else [schema["type"]]
        if not any(_is_type(value, t) for t in types):
            raise ValueError(f"{path}: {value!r:.80} is not of type {' or '.join(types)}")
    if "enum" in schema and not any(value == e and type(value) is type(e) for e in schema["enum"]):
        raise ValueError(f"{path}: {value!r:.80} is not one of {schema['enum']}")
    if "minimum" in schema and _is_type(value, "number") and value < schema["minimum"]:
        raise ValueError(f"{path}: {value} is below the minimum {schema['minimum']}")
    if isinstance(value, dict):
        props = schema.get("properties", {})
        for key in schema.get("required", []):
            if key not in value:
                raise ValueError(f"{path}: required property {key!r} is missing")
        extra = schema.get("additionalProperties", True)
        for key, item in value.items():
            if key in props:
                _check(item, props[key], root, f"{path}.{key}")
            elif extra is False:
                raise ValueError(f"{path}: property {key!r} is not in the schema")
            elif isinstance(extra, dict):
                _check(item, extra, root, f"{path}.{key}")
    if isinstance(value, list):
        if "minItems" in schema and len(value) < schema["minItems"]:
            raise ValueError(f"{path}: {len(value)} items, fewer than {schema['minItems']}")
        if "maxItems" in schema and len(value) > schema["maxItems"]:
            raise ValueError(f"{path}: {len(value)} items, more than {schema['maxItems']}")
        if "items" in schema:
            for i, item in enumerate(value):
                _check(item, schema["items"], root, f"{path}[{i}]")
