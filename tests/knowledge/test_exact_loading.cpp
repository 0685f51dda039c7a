// Exactness: valid input gives exactly its graph (issue #10, "Exactness").
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "airet/knowledge/dl_check.hpp"
#include "kb_test_support.hpp"

using namespace airet::knowledge;
using namespace airet::knowledge::testing;

namespace {

const char* kRdfOpen =
    "<?xml version=\"1.0\"?>\n"
    "<rdf:RDF xmlns:rdf=\"http://www.w3.org/1999/02/22-rdf-syntax-ns#\" xmlns:ex=\"http://x/\">\n";

std::set<TermId> subjects_of(const KnowledgeBase& kb, TermId p) {
  std::set<TermId> out;
  kb.for_each_fact([&](const Fact& f) {
    if (f.triple.predicate == p && f.origin == Origin::Asserted) out.insert(f.triple.subject);
  });
  return out;
}

std::vector<std::string> messages(const std::vector<Diagnostic>& ds, Severity severity) {
  std::vector<std::string> out;
  for (const auto& d : ds)
    if (d.severity == severity) out.push_back(d.to_string());
  return out;
}

}  // namespace

TEST(KnowledgeExact, GeneratedBlankNodesNeverMeetADocumentsNodeId) {
  // OWLAPI/Protégé write rdf:nodeID="genidN"; raptor's own labels were "genidN" too.
  TempDir dir;
  const auto file = dir.write("b.rdf", std::string(kRdfOpen) +
                                           "<rdf:Description><ex:p>anonymous</ex:p>"
                                           "</rdf:Description>\n"
                                           "<rdf:Description rdf:nodeID=\"genid1\">"
                                           "<ex:p>named</ex:p></rdf:Description>\n"
                                           "<rdf:Description rdf:nodeID=\"genid2\">"
                                           "<ex:p>other</ex:p></rdf:Description>\n</rdf:RDF>\n");
  const auto kb = KnowledgeBase::load({file});
  EXPECT_EQ(subjects_of(kb, kb.find_iri("http://x/p")).size(), 3U);
}

TEST(KnowledgeExact, BlankNodeLabelsDoNotDependOnWhatWasLoadedBefore) {
  TempDir dir;
  const std::string anonymous =
      std::string(kRdfOpen) + "<rdf:Description><ex:p>a</ex:p></rdf:Description>\n</rdf:RDF>\n";
  const auto first = dir.write("a.rdf", anonymous);
  const auto second = dir.write("b.rdf", anonymous);
  const auto alone = KnowledgeBase::load({second});
  const auto after = KnowledgeBase::load({first, second});
  auto label_in = [](const KnowledgeBase& kb, std::size_t file_number) {
    std::string label;
    kb.for_each_fact([&](const Fact& f) {
      const auto& t = kb.term(f.triple.subject);
      if (t.kind == TermKind::Blank &&
          t.text.rfind("f" + std::to_string(file_number) + "_", 0) == 0)
        label = t.text.substr(t.text.find('_'));
    });
    return label;
  };
  ASSERT_FALSE(label_in(alone, 1).empty());
  EXPECT_EQ(label_in(alone, 1), label_in(after, 2));
}

TEST(KnowledgeExact, LongStringWithAQuoteBeforeABackslashLoads) {
  // Valid Turtle that serd 0.30.16 rejects with "invalid escape".
  TempDir dir;
  const auto file = dir.write("long.ttl",
                              "<http://x/a> <http://x/p> \"\"\"say \"\\\\ here\"\"\" .\n"
                              "<http://x/a> <http://x/q> \"\"\"two \"\"\\\\ and \"\\n.\"\"\" .\n"
                              "<http://x/a> <http://x/r> '''single '\\\\ quote''' .\n"
                              "<http://x/a> <http://x/s> \"after\" .\n");
  const auto kb = KnowledgeBase::load({file});
  const TermId a = kb.find_iri("http://x/a");
  EXPECT_EQ(kb.text(a, kb.find_iri("http://x/p")), "say \"\\ here");
  EXPECT_EQ(kb.text(a, kb.find_iri("http://x/q")), "two \"\"\\ and \"\n.");
  EXPECT_EQ(kb.text(a, kb.find_iri("http://x/r")), "single '\\ quote");
  const auto where =
      kb.location({a, kb.find_iri("http://x/s"), kb.object(a, kb.find_iri("http://x/s"))});
  ASSERT_TRUE(where);
  EXPECT_EQ(where->line, 4U);
}

TEST(KnowledgeExact, UserDatatypeAsRangeIsNotAClass) {
  TempDir dir;
  const auto file = dir.write(
      "dt.ttl", std::string(kPrefixes) +
                    "lab:Percent a rdfs:Datatype ; owl:equivalentClass [ a rdfs:Datatype ;\n"
                    "  owl:onDatatype xsd:double ] .\n"
                    "lab:share a owl:DatatypeProperty ; rdfs:range lab:Percent .\n"
                    "lab:X a owl:NamedIndividual ; lab:share \"12.5\"^^lab:Percent .\n");
  const auto kb = KnowledgeBase::load({file});
  for (const auto& d : kb.validate())
    EXPECT_EQ(d.message.find("as range but the value"), std::string::npos) << d.to_string();
}

TEST(KnowledgeExact, TheSameOntologyTwiceInAFolderLoadsOnce) {
  TempDir dir;
  const std::string ttl = std::string(kPrefixes) +
                          "<http://x/onto> a owl:Ontology .\n"
                          "lab:A a owl:Class ; rdfs:subClassOf [ a owl:Restriction ;\n"
                          "  owl:onProperty lab:p ; owl:someValuesFrom lab:B ] .\n";
  dir.write("onto.ttl", ttl);
  dir.write("onto.owl", std::string(kRdfOpen) +
                            "<rdf:Description rdf:about=\"http://x/onto\">\n"
                            "<rdf:type rdf:resource=\"http://www.w3.org/2002/07/owl#Ontology\"/>"
                            "</rdf:Description>\n"
                            "<rdf:Description rdf:about=\"http://purl.org/airet/airlab#A\">\n"
                            "<rdf:type rdf:resource=\"http://www.w3.org/2002/07/owl#Class\"/>"
                            "<rdfs:subClassOf xmlns:rdfs=\"http://www.w3.org/2000/01/rdf-schema#\">"
                            "<owl:Restriction xmlns:owl=\"http://www.w3.org/2002/07/owl#\">"
                            "<owl:onProperty rdf:resource=\"http://purl.org/airet/airlab#p\"/>"
                            "<owl:someValuesFrom rdf:resource=\"http://purl.org/airet/airlab#B\"/>"
                            "</owl:Restriction></rdfs:subClassOf></rdf:Description>\n</rdf:RDF>\n");
  const auto once = KnowledgeBase::load({dir.path() / "onto.ttl"});
  const auto both = KnowledgeBase::load({dir.path()});
  EXPECT_EQ(both.stats().asserted_triples, once.stats().asserted_triples);
  const auto warnings = messages(both.diagnostics(), Severity::Warning);
  ASSERT_EQ(warnings.size(), 1U);
  // the Turtle save is kept, the RDF/XML one skipped
  EXPECT_NE(warnings[0].find("onto.owl:4: warning: ontology <http://x/onto> is already loaded"),
            std::string::npos)
      << warnings[0];
}

// Two files with one ontology IRI that do not hold the same facts: dropping either would lose
// knowledge silently, so the load is refused naming both files.
TEST(KnowledgeExact, TheSameOntologyIriWithDifferentFactsIsRefusedNamingBothFiles) {
  TempDir dir;
  const std::string head = std::string(kPrefixes) + "<http://x/onto> a owl:Ontology .\n";
  dir.write("a.ttl", head + "lab:A a owl:Class .\n");
  dir.write("b.ttl", head + "lab:A a owl:Class .\n\nlab:Extra a lab:A .\n");
  try {
    (void)KnowledgeBase::load({dir.path()});
    FAIL() << "two versions of one ontology accepted";
  } catch (const KnowledgeError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("b.ttl:"), std::string::npos) << what;
    EXPECT_NE(what.find("a.ttl"), std::string::npos) << what;
    EXPECT_NE(what.find("1 triple(s)"), std::string::npos) << what;
    const auto extra_line = std::count(head.begin(), head.end(), '\n') + 3;  // after a blank line
    EXPECT_NE(what.find("line " + std::to_string(extra_line)), std::string::npos) << what;
  }
  // collecting errors: the first file is loaded, the second refused with an error
  LoadOptions collect;
  collect.throw_on_error = false;
  const auto kb = KnowledgeBase::load({dir.path()}, collect);
  EXPECT_EQ(kb.stats().asserted_triples,
            KnowledgeBase::load({dir.path() / "a.ttl"}).stats().asserted_triples);
  EXPECT_EQ(messages(kb.diagnostics(), Severity::Error).size(), 1U);
}

TEST(KnowledgeExact, CatalogXmlBaseOnGroupIsHonoured) {
  TempDir dir;
  std::filesystem::create_directories(dir.path() / "sub" / "deeper");
  dir.write("sub/deeper/tbox.ttl",
            "<http://x/tbox> a <http://www.w3.org/2002/07/owl#Ontology> .\n"
            "<http://x/T> <http://x/p> \"in the tbox\" .\n");
  dir.write("catalog-v001.xml",
            "<?xml version=\"1.0\"?>\n<catalog prefer=\"public\" "
            "xmlns=\"urn:oasis:names:tc:entity:xmlns:xml:catalog\">\n"
            "  <group xml:base=\"sub/\">\n"
            "    <uri name=\"http://x/tbox\" uri=\"deeper/tbox.ttl\"/>\n  </group>\n</catalog>\n");
  const auto store = dir.write("store.ttl",
                               "<http://x/store> <http://www.w3.org/2002/07/owl#imports> "
                               "<http://x/tbox> .\n");
  const auto kb = KnowledgeBase::load({store});
  ASSERT_EQ(kb.loaded_files().size(), 2U);
  EXPECT_EQ(kb.loaded_files()[1].filename(), "tbox.ttl");
}

TEST(KnowledgeExact, DlCheckOfNothingIsNoVerdict) {
  const KnowledgeBase empty;
  DlCheckOptions options;
  options.konclude = "/bin/true";  // executable: so only "nothing was loaded" can stop it
  const auto result = dl_check(empty, options);
  EXPECT_FALSE(result.ran);
  EXPECT_EQ(result.no_verdict_reason, "nothing was loaded");
}

TEST(KnowledgeExact, DlCheckOfACrashingReasonerNamesTheSignal) {
  TempDir dir;
  const auto script = dir.write("crash.sh", "#!/bin/sh\nkill -SEGV $$\n");
  std::filesystem::permissions(script, std::filesystem::perms::owner_all);
  DlCheckOptions options;
  options.konclude = script;
  const auto result = dl_check(load_mini(), options);
  EXPECT_FALSE(result.ran);
  EXPECT_EQ(result.no_verdict_reason, "Konclude crashed with signal 11 (SIGSEGV)");
  EXPECT_TRUE(has_errors(result.diagnostics));
}
