"""The hand-written readers against the libraries they replace, on random documents."""

import json

import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

from gisynth.spec import compose, source

scalars = st.one_of(st.none(), st.booleans(), st.integers(-10**12, 10**12), st.text(max_size=8),
                    st.floats(allow_nan=False, allow_infinity=False))
documents = st.recursive(scalars, lambda inner: st.one_of(st.lists(inner, max_size=4),
                                                          st.dictionaries(st.text(max_size=5), inner, max_size=4)),
                         max_leaves=25)


def shape(node: yaml.Node | compose.Node, text: str) -> tuple:
    """A node graph as comparable values: kind, tag, value or children, style, and the editor's
    line and column of its start (as ``compose`` keeps it)."""
    if isinstance(node, yaml.Node):
        kind = {yaml.ScalarNode: "scalar", yaml.SequenceNode: "seq", yaml.MappingNode: "map"}[type(node)]
        tag, value, where = node.tag, node.value, source.TextPositions(text).of_mark(node.start_mark)
        style = node.style if kind == "scalar" else None
    else:
        kind = {compose.SCALAR: "scalar", compose.SEQUENCE: "seq", compose.MAPPING: "map"}[node[compose.KIND]]
        tag, value, where = node[compose.TAG], node[compose.VALUE], (node[compose.LINE], node[compose.COLUMN])
        style = node[compose.STYLE] if kind == "scalar" else None
    if kind == "scalar":
        return (kind, tag, value, style or None, where)  # libyaml: "" for plain
    if kind == "seq":
        return (kind, tag, tuple(shape(n, text) for n in value), where)
    return (kind, tag, tuple((shape(k, text), shape(v, text)) for k, v in value), where)


def compose_text(text: str, loader: type | None = None) -> compose.Node | None:
    positions = source.TextPositions(text)
    return compose.compose(text, positions.editor_at, loader)


@settings(max_examples=150, deadline=None)
@given(documents, st.booleans(), st.sampled_from([yaml.SafeLoader, compose.FAST_LOADER]))
def test_the_iterative_composer_matches_pyyaml(document, flow, loader):
    text = yaml.safe_dump({"root": document, "again": document}, default_flow_style=flow, allow_unicode=True)
    assert shape(compose_text(text, loader), text) == shape(yaml.compose(text, Loader=yaml.SafeLoader), text)


def test_anchors_and_aliases_compose_to_the_same_node():
    text = "a: &x [1, {b: 2}]\nc: *x\n"
    root = compose_text(text)
    assert root[compose.VALUE][0][1] is root[compose.VALUE][1][1]
    assert shape(root, text) == shape(yaml.compose(text, Loader=yaml.SafeLoader), text)


@settings(max_examples=100, deadline=None)
@given(documents, st.booleans())
def test_positions_found_again_on_demand_are_those_of_the_nodes(document, flow):
    """The source map reads the text again for its marks (from the events; through the builder
    when ``again`` is an alias of ``root``): each value's mark is its node's start, and the quoted
    values are those PyYAML composes with a quote style (keys are strings here)."""
    text = yaml.safe_dump({"root": document, "again": document}, default_flow_style=flow, allow_unicode=True)
    data, where = source.parse_yaml(text)
    positions = source.TextPositions(text)
    expected: dict = {}
    quoted: set = set()

    def walk(node: yaml.Node, loc: tuple) -> None:
        expected.setdefault(loc, positions.of_mark(node.start_mark))
        if isinstance(node, yaml.MappingNode):
            for key, value in node.value:
                walk(value, loc + (key.value,))
        elif isinstance(node, yaml.SequenceNode):
            for index, item in enumerate(node.value):
                walk(item, loc + (index,))
        elif node.style in ("'", '"'):
            quoted.add(loc)

    walk(yaml.compose(text, Loader=yaml.SafeLoader), ())
    assert where.marks == expected and where.quoted == quoted


@settings(max_examples=150, deadline=None)
@given(documents, st.booleans())
def test_parse_json_matches_json_loads_within_the_limits(document, ascii_only):
    text = json.dumps(document, ensure_ascii=ascii_only, indent=1 if ascii_only else None)
    assert source.parse_json(text, None) == json.loads(text)
