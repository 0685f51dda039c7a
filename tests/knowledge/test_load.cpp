#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "kb_test_support.hpp"

using namespace airet::knowledge;
using namespace airet::knowledge::testing;

namespace {

std::set<std::string> asserted_triples(const KnowledgeBase& kb) {
  std::set<std::string> out;
  kb.for_each_fact([&](const Fact& f) {
    if (f.origin == Origin::Asserted)
      out.insert(kb.display(f.triple.subject) + " " + kb.display(f.triple.predicate) + " " +
                 kb.display(f.triple.object));
  });
  return out;
}

std::string error_text(const std::function<void()>& fn) {
  try {
    fn();
  } catch (const KnowledgeError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(KnowledgeLoad, TurtleFixtureLoadsWithEveryTriple) {
  const auto kb = load_mini();
  // serdi counts 37 triples in the ABox; the TBox adds its own.
  EXPECT_GT(kb.stats().asserted_triples, 37U);
  EXPECT_TRUE(kb.diagnostics().empty()) << kb.diagnostics().front().to_string();
  const TermId tiago = kb.find_iri(lab_iri("Tiago2"));
  ASSERT_NE(tiago, kNoTerm);
  EXPECT_EQ(kb.objects(tiago, kb.find_iri(airet_iri("hasArm"))).size(), 2U);
}

TEST(KnowledgeLoad, RdfXmlCopyGivesTheSameGraph) {
  const auto turtle = load_mini();
  const auto xml = KnowledgeBase::load({data("mini-tbox.rdf"), data("mini-abox.owl")});
  EXPECT_EQ(asserted_triples(turtle), asserted_triples(xml));
  EXPECT_EQ(turtle.stats().inferred_triples, xml.stats().inferred_triples);
}

TEST(KnowledgeLoad, NTriplesLoads) {
  TempDir dir;
  const auto file = dir.write("a.nt",
                              "<http://x/a> <http://x/p> \"1.5\"^^<http://www.w3.org/2001/"
                              "XMLSchema#double> .\n<http://x/a> <http://x/q> <http://x/b> .\n");
  const auto kb = KnowledgeBase::load({file});
  EXPECT_EQ(kb.stats().asserted_triples, 2U);
  EXPECT_EQ(kb.number(kb.find_iri("http://x/a"), kb.find_iri("http://x/p")), 1.5);
}

TEST(KnowledgeLoad, FolderLoadsEveryRdfFileAndSkipsOthers) {
  TempDir dir;
  std::filesystem::copy_file(data("mini-tbox.ttl"), dir.path() / "a.ttl");
  std::filesystem::copy_file(data("mini-abox.ttl"), dir.path() / "b.ttl");
  dir.write("notes.yaml", "not: rdf\n");
  const auto kb = KnowledgeBase::load({dir.path()});
  EXPECT_EQ(kb.loaded_files().size(), 2U);
  EXPECT_EQ(asserted_triples(kb), asserted_triples(load_mini()));
  // the ABox imports the TBox by IRI; it was loaded from the same folder, so no warning
  EXPECT_TRUE(kb.diagnostics().empty()) << kb.diagnostics().front().to_string();
}

TEST(KnowledgeLoad, ImportResolvedThroughProtegeCatalog) {
  const auto kb = KnowledgeBase::load({data("imports/store.ttl")});
  ASSERT_EQ(kb.loaded_files().size(), 2U);
  EXPECT_EQ(kb.loaded_files()[1].filename(), "mini-tbox.ttl");
  // the TBox came in: the robot is a cora:Robot by subclass entailment
  EXPECT_TRUE(kb.is_instance_of(kb.find_iri(lab_iri("Tiago2")),
                                kb.find_iri("http://purl.org/ieee1872-owl/cora#Robot")));
}

TEST(KnowledgeLoad, ImportResolvedToSiblingFile) {
  TempDir dir;
  dir.write("extra.ttl", std::string(kPrefixes) + "lab:Thing1 a owl:NamedIndividual .\n");
  const auto main = dir.write("main.ttl", std::string(kPrefixes) +
                                              "<http://example.org/main> a owl:Ontology ;\n"
                                              "  owl:imports <http://example.org/onto/extra> .\n");
  const auto kb = KnowledgeBase::load({main});
  EXPECT_EQ(kb.loaded_files().size(), 2U);
  EXPECT_NE(kb.resolve("Thing1"), kNoTerm);
}

TEST(KnowledgeLoad, UnresolvedImportIsReportedNeverFetched) {
  TempDir dir;
  const auto main = dir.write("main.ttl", std::string(kPrefixes) +
                                              "<http://example.org/main> a owl:Ontology ;\n"
                                              "  owl:imports <http://example.org/nowhere> .\n");
  const auto kb = KnowledgeBase::load({main});
  ASSERT_EQ(kb.diagnostics().size(), 1U);
  EXPECT_EQ(kb.diagnostics()[0].line, 8U);  // 6 prefix lines, then the import
  EXPECT_NE(kb.diagnostics()[0].message.find("http://example.org/nowhere"), std::string::npos);
}

TEST(KnowledgeLoad, TurtleSyntaxErrorNamesFileAndLine) {
  TempDir dir;
  const auto file = dir.write("bad.ttl", std::string(kPrefixes) +
                                             "lab:A a airet:Product .\n"
                                             "lab:B a airet:Product ;; airet:width .\n");
  const auto what = error_text([&] { (void)KnowledgeBase::load({file}); });
  EXPECT_EQ(what.rfind(file.string() + ":8: ", 0), 0U) << what;
}

TEST(KnowledgeLoad, UndefinedPrefixHasALine) {
  TempDir dir;
  const auto file = dir.write("bad.ttl", std::string(kPrefixes) + "\nlab:A a nope:Product .\n");
  const auto what = error_text([&] { (void)KnowledgeBase::load({file}); });
  EXPECT_EQ(what.rfind(file.string() + ":8: ", 0), 0U) << what;
  EXPECT_NE(what.find("nope"), std::string::npos) << what;
}

TEST(KnowledgeLoad, RdfXmlSyntaxErrorNamesFileAndLine) {
  TempDir dir;
  const auto file =
      dir.write("bad.rdf",
                "<?xml version=\"1.0\"?>\n"
                "<rdf:RDF xmlns:rdf=\"http://www.w3.org/1999/02/22-rdf-syntax-ns#\">\n"
                "  <rdf:Description rdf:about=\"http://x/a\">\n"
                "  </rdf:Descriptio>\n"
                "</rdf:RDF>\n");
  const auto what = error_text([&] { (void)KnowledgeBase::load({file}); });
  EXPECT_EQ(what.rfind(file.string() + ":4: ", 0), 0U) << what;
}

TEST(KnowledgeLoad, CollectsErrorsWhenAsked) {
  TempDir dir;
  const auto bad = dir.write("bad.ttl", "this is not turtle\n");
  LoadOptions options;
  options.throw_on_error = false;
  const auto kb = KnowledgeBase::load({bad, data("mini-tbox.ttl")}, options);
  ASSERT_TRUE(has_errors(kb.diagnostics()));
  EXPECT_EQ(kb.diagnostics()[0].file, bad.string());
  EXPECT_EQ(kb.diagnostics()[0].line, 1U);
  EXPECT_NE(kb.resolve("airet:Gripper"), kNoTerm);  // the good file was still read
}

TEST(KnowledgeLoad, MissingPathIsAnError) {
  const auto what = error_text([] { (void)KnowledgeBase::load({"/nonexistent/kb.ttl"}); });
  EXPECT_NE(what.find("/nonexistent/kb.ttl"), std::string::npos);
}

TEST(KnowledgeLoad, DeepTurtleNestingIsRejectedNotCrashing) {
  TempDir dir;
  std::string text = std::string(kPrefixes) + "lab:A airet:p ";
  for (int i = 0; i < 100000; ++i) text += "( ";
  const auto file = dir.write("deep.ttl", text);
  const auto what = error_text([&] { (void)KnowledgeBase::load({file}); });
  EXPECT_NE(what.find("nesting deeper"), std::string::npos) << what;
  EXPECT_EQ(what.rfind(file.string() + ":7: ", 0), 0U) << what;
}

TEST(KnowledgeLoad, DeepXmlNestingIsRejectedQuickly) {
  TempDir dir;
  std::string text =
      "<?xml version=\"1.0\"?>\n<rdf:RDF "
      "xmlns:rdf=\"http://www.w3.org/1999/02/22-rdf-syntax-ns#\">\n";
  for (int i = 0; i < 100000; ++i) text += "<a>";
  const auto file = dir.write("deep.rdf", text);
  const auto what = error_text([&] { (void)KnowledgeBase::load({file}); });
  EXPECT_NE(what.find("nesting deeper"), std::string::npos) << what;
}

TEST(KnowledgeLoad, NulByteIsRejectedWithLine) {
  TempDir dir;
  std::string text = std::string(kPrefixes) + "lab:A a owl:Thing .\nlab:B a ";
  text += '\0';
  text += "owl:Thing .\n";
  const auto file = dir.write("nul.ttl", text);
  const auto what = error_text([&] { (void)KnowledgeBase::load({file}); });
  EXPECT_EQ(what.rfind(file.string() + ":8: ", 0), 0U) << what;
}

TEST(KnowledgeLoad, XmlExternalEntitiesAreNotLoaded) {
  TempDir dir;
  const auto secret = dir.write("secret.txt", "TOPSECRET");
  const auto file = dir.write(
      "xxe.rdf", "<?xml version=\"1.0\"?>\n<!DOCTYPE rdf:RDF [ <!ENTITY xxe SYSTEM \"file://" +
                     secret.string() +
                     "\"> ]>\n"
                     "<rdf:RDF xmlns:rdf=\"http://www.w3.org/1999/02/22-rdf-syntax-ns#\" "
                     "xmlns:ex=\"http://x/\">\n"
                     "  <rdf:Description rdf:about=\"http://x/a\"><ex:p>&xxe;</ex:p>"
                     "</rdf:Description>\n</rdf:RDF>\n");
  LoadOptions options;
  options.throw_on_error = false;
  const auto kb = KnowledgeBase::load({file}, options);
  bool leaked = false;
  kb.for_each_fact([&](const Fact& f) {
    if (kb.term(f.triple.object).text.find("TOPSECRET") != std::string::npos) leaked = true;
  });
  EXPECT_FALSE(leaked);
}

TEST(KnowledgeLoad, InternalEntitiesAsProtegeWritesThemStillWork) {
  TempDir dir;
  const auto file = dir.write(
      "ent.rdf",
      "<?xml version=\"1.0\"?>\n<!DOCTYPE rdf:RDF [ <!ENTITY ex \"http://x/\" > ]>\n"
      "<rdf:RDF xmlns:rdf=\"http://www.w3.org/1999/02/22-rdf-syntax-ns#\" xmlns:ex=\"http://x/\">\n"
      "  <rdf:Description rdf:about=\"&ex;a\"><ex:p rdf:resource=\"&ex;b\"/></rdf:Description>\n"
      "</rdf:RDF>\n");
  const auto kb = KnowledgeBase::load({file});
  EXPECT_NE(kb.object(kb.find_iri("http://x/a"), kb.find_iri("http://x/p")), kNoTerm);
}

TEST(KnowledgeLoad, InvalidLiteralLexicalFormIsReported) {
  TempDir dir;
  const auto file =
      dir.write("lit.ttl", std::string(kPrefixes) + "lab:A airet:width \"1.2.3\"^^xsd:double .\n");
  const auto kb = KnowledgeBase::load({file});  // loads; the check reports it
  ASSERT_EQ(kb.diagnostics().size(), 1U);
  EXPECT_EQ(kb.diagnostics()[0].check, "datatype");
  EXPECT_EQ(kb.diagnostics()[0].line, 7U);
  EXPECT_NE(kb.diagnostics()[0].message.find("1.2.3"), std::string::npos);
}

TEST(KnowledgeLoad, BlankNodesOfDifferentFilesStayApart) {
  TempDir dir;
  const auto a = dir.write("a.ttl", "_:x <http://x/p> \"a\" .\n");
  const auto b = dir.write("b.ttl", "_:x <http://x/p> \"b\" .\n");
  const auto kb = KnowledgeBase::load({a, b});
  const TermId p = kb.find_iri("http://x/p");
  EXPECT_EQ(kb.subjects(p, kb.find_iri("http://x/p")).size(), 0U);
  std::set<TermId> subjects;
  kb.for_each_fact([&](const Fact& f) {
    if (f.triple.predicate == p) subjects.insert(f.triple.subject);
  });
  EXPECT_EQ(subjects.size(), 2U);
}
