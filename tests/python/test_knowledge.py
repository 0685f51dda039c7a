"""airet.KnowledgeBase: loading, typed access, updates, the journal, checks and errors."""
import pytest

import airet
from conftest import AIRLAB


def test_load_and_stats(kb):
    stats = kb.stats()
    assert stats["files"] >= 2
    assert stats["asserted_triples"] > 100 and stats["inferred_triples"] > 0
    assert stats["individuals"] > 10
    assert any(str(f).endswith("robots.ttl") for f in kb.loaded_files)


def test_typed_access_in_si_units(kb):
    assert kb.number("CerealBox1", "airet:width") == pytest.approx(0.20)
    assert kb.number("CerealBox1", "lab:nothingHere" if "lab:nothingHere" in kb
                     else "airet:gripMaxWidth") is None
    assert kb.number("ServoGripRightTiago2", "airet:gripMaxWidth") == pytest.approx(0.15)
    assert kb.text("CerealBox1", "rdfs:label") == "cereal box"


def test_entailment_reaches_parts_and_classes(kb):
    parts = kb.objects("Tiago2", "airet:hasPart")
    assert {"LeftArmTiago2", "RightArmTiago2", "VacuumGripTiago2"} <= set(parts)
    assert kb.is_instance_of("VacuumGripTiago2", "airet:Gripper")
    assert "VacuumGripper" in kb.most_specific_types("VacuumGripTiago2")
    assert "Tiago2" in kb.instances_of("Robot")
    assert kb.resolve("Tiago2").endswith("Tiago2") and kb.resolve("NoSuchThing") is None
    origins = {origin for _, _, origin in kb.facts("Tiago2")}
    assert origins == {"asserted", "inferred"}


def test_unknown_name_lists_the_closest(kb):
    with pytest.raises(airet.UnknownNameError) as raised:
        kb.number("CerealBox9", "airet:width")
    assert "CerealBox1" in raised.value.suggestions
    assert raised.value.name == "CerealBox9"
    assert isinstance(raised.value, airet.KnowledgeError) and isinstance(raised.value, LookupError)


def test_updates_are_typed_and_versioned(kb):
    version = kb.version
    kb.set("CerealBox1", "airet:width", 0.25)
    assert kb.number("CerealBox1", "airet:width") == pytest.approx(0.25)
    assert kb.version == version + 1
    assert kb.version_of("CerealBox1") == kb.version
    kb.set("CerealBox1", "airet:width", airet.Literal("0.5", "xsd:double"))
    assert kb.number("CerealBox1", "airet:width") == pytest.approx(0.5)
    kb.set("ServomotorLeftTiago1", "airet:hasHealth", "airet:Failed")
    assert kb.value("ServomotorLeftTiago1", "airet:hasHealth") == "Failed"
    with pytest.raises(airet.KnowledgeError, match="1.2.3"):
        kb.set("CerealBox1", "airet:width", airet.Literal("1.2.3", "xsd:double"))
    assert kb.remove("CerealBox1", "airet:width", airet.Literal("0.5", "xsd:double"))
    assert kb.number("CerealBox1", "airet:width") is None


def test_journal_survives_a_reload(tmp_path):
    journal = tmp_path / "updates.journal"
    first = airet.KnowledgeBase(AIRLAB, journal=journal)
    first.set("ServomotorLeftTiago1", "airet:hasHealth", "airet:Failed")
    first.set("CerealBox1", "airet:width", 0.3)
    assert first.journal == journal and journal.exists()
    del first
    again = airet.KnowledgeBase(AIRLAB, journal=journal)
    assert again.value("ServomotorLeftTiago1", "airet:hasHealth") == "Failed"
    assert again.number("CerealBox1", "airet:width") == pytest.approx(0.3)
    plain = airet.KnowledgeBase(AIRLAB)
    assert plain.value("ServomotorLeftTiago1", "airet:hasHealth") != "Failed"


def test_a_second_load_reads_the_image(tmp_path):
    first = airet.KnowledgeBase(AIRLAB, image_cache=tmp_path)
    assert first.stats()["image_cache"].startswith("written to ")
    second = airet.KnowledgeBase(AIRLAB, image_cache=tmp_path)
    assert second.stats()["image_cache"].startswith("loaded from ")
    assert second.stats()["asserted_triples"] == first.stats()["asserted_triples"]
    assert second.value("ServomotorLeftTiago1", "airet:hasHealth") == "Healthy"
    assert airet.KnowledgeBase(AIRLAB).stats()["image_cache"] == ""


def test_save_turtle_round_trips(kb, tmp_path):
    kb.set("CerealBox1", "airet:width", 0.21)
    out = tmp_path / "snapshot.ttl"
    kb.save_turtle(out)
    reloaded = airet.KnowledgeBase([str(out)])
    assert reloaded.number("CerealBox1", "airet:width") == pytest.approx(0.21)


def test_syntax_error_names_file_and_line(tmp_path):
    bad = tmp_path / "bad.ttl"
    bad.write_text("@prefix ex: <http://example.org/> .\nex:a ex:b ex:c .\nex:d ex:e .\n")
    with pytest.raises(airet.KnowledgeError, match=r"bad\.ttl:3"):
        airet.KnowledgeBase([str(bad)])


def test_load_text_and_validate():
    kb = airet.KnowledgeBase()
    kb.load_text("@prefix ex: <http://example.org/> .\nex:a ex:b ex:c .\n", name="inline.ttl")
    assert kb.objects("ex:a", "ex:b") == ["c"] if "ex:a" in kb else kb.objects(
        "http://example.org/a", "http://example.org/b") == ["c"]
    assert all(isinstance(d, airet.Diagnostic) for d in kb.validate())
    with pytest.raises(ValueError, match="syntax must be"):
        kb.load_text("", syntax="yaml")
