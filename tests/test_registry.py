"""The family registry (inference.registry) is the one list: the engine's proposers, the synthesis generators, the
studio's Fit as menu, the evaluation's titles and the published figures all name exactly its families."""

from __future__ import annotations

import pytest

from inference import registry


def test_the_engine_has_one_proposer_per_registry_name_and_nothing_else():
    from inference.reconstruct.families import GROUPS, PROPOSERS
    from inference.reconstruct.fit.search import families_for

    assert set(PROPOSERS) == set(registry.PROPOSER_NAMES)
    assert GROUPS == {"primitive": ("box", "cylinder", "sphere", "cone", "torus"),
                      "translation": ("translation", "loop")}
    for name in registry.fit_as_choices():
        assert families_for(name)
    assert families_for("utensil") == ["utensil"]


def test_synthesis_draws_the_registry_generators_in_its_order():
    from inference.synthesis.parts import FAMILIES

    assert list(FAMILIES) == [g.name for g in registry.GENERATORS]
    assert registry.family_of_generator("spoon").name == registry.family_of_generator("fork").name == "utensil"
    with pytest.raises(KeyError, match="loop"):
        registry.family_of_generator("loop")


def test_the_panel_offers_every_proposer_and_family_including_loop():
    pytest.importorskip("PySide6")
    from app.reconstruct_panel import FAMILIES
    from app.session import ReconstructOptions

    assert "loop" in FAMILIES and "primitive" in FAMILIES and len(set(FAMILIES)) == len(FAMILIES)
    assert set(registry.PROPOSER_NAMES) <= set(FAMILIES)
    for method in registry.METHODS:
        ReconstructOptions(method=method)


def test_evaluation_titles_and_published_figures_come_from_the_registry():
    from inference.evaluate.methods import METHODS
    from inference.evaluate.published import FAMILY_TITLES, PARTS

    assert FAMILY_TITLES == {"primitive": "Primitive", "translation": "Translation", "bridge_loop": "Bridge",
                             "boolean": "Boolean", "array": "Array", "fill_grid": "Fill grid", "spoon": "Spoon",
                             "fork": "Fork"}
    assert PARTS[0].iou_percent == {"primitive": 94.81, "translation": 83.45, "bridge_loop": 89.16,
                                    "boolean": 96.13, "array": 78.90}
    assert METHODS == (*registry.METHODS, "box")
