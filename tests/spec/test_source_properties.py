"""The hand-written readers against the libraries they replace, on random documents."""

import json

import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

from gisynth.spec import source

scalars = st.one_of(st.none(), st.booleans(), st.integers(-10**12, 10**12), st.text(max_size=8),
                    st.floats(allow_nan=False, allow_infinity=False))
documents = st.recursive(scalars, lambda inner: st.one_of(st.lists(inner, max_size=4),
                                                          st.dictionaries(st.text(max_size=5), inner, max_size=4)),
                         max_leaves=25)


def shape(node: yaml.Node) -> tuple:
    """A node graph as comparable values: kind, tag, value or children, and start position."""
    where = (node.start_mark.line, node.start_mark.column, node.start_mark.index)
    if isinstance(node, yaml.ScalarNode):
        return ("scalar", node.tag, node.value, where)
    if isinstance(node, yaml.SequenceNode):
        return ("seq", node.tag, tuple(shape(n) for n in node.value), where)
    return ("map", node.tag, tuple((shape(k), shape(v)) for k, v in node.value), where)


@settings(max_examples=150, deadline=None)
@given(documents, st.booleans(), st.sampled_from([yaml.SafeLoader, source._FAST_COMPOSER]))
def test_the_iterative_composer_matches_pyyaml(document, flow, loader):
    text = yaml.safe_dump({"root": document, "again": document}, default_flow_style=flow, allow_unicode=True)
    assert shape(source._compose(text, loader)) == shape(yaml.compose(text, Loader=yaml.SafeLoader))


def test_anchors_and_aliases_compose_to_the_same_node():
    text = "a: &x [1, {b: 2}]\nc: *x\n"
    root = source._compose(text)
    assert root.value[0][1] is root.value[1][1]
    assert shape(root) == shape(yaml.compose(text, Loader=yaml.SafeLoader))


@settings(max_examples=150, deadline=None)
@given(documents, st.booleans())
def test_parse_json_matches_json_loads_within_the_limits(document, ascii_only):
    text = json.dumps(document, ensure_ascii=ascii_only, indent=1 if ascii_only else None)
    assert source.parse_json(text, None) == json.loads(text)
