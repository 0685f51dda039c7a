// Strictness: invalid input is refused with FILE:LINE (issue #10, "Strictness").
#include <gtest/gtest.h>

#include "kb_test_support.hpp"

using namespace airet::knowledge;
using namespace airet::knowledge::testing;

namespace {

const char* kRdfOpen =
    "<?xml version=\"1.0\"?>\n"
    "<rdf:RDF xmlns:rdf=\"http://www.w3.org/1999/02/22-rdf-syntax-ns#\" xmlns:ex=\"http://x/\">\n";

// The first error of loading `text` as the file `name`, or an empty diagnostic.
Diagnostic first_error(const std::string& name, const std::string& text) {
  TempDir dir;
  const auto file = dir.write(name, text);
  LoadOptions options;
  options.throw_on_error = false;
  const auto kb = KnowledgeBase::load({file}, options);
  for (const auto& d : kb.diagnostics())
    if (d.severity == Severity::Error) return d;
  return {};
}

}  // namespace

// ---- N-Triples ------------------------------------------------------------------------------

TEST(KnowledgeStrict, NTriplesRefusesTheAKeyword) {
  const auto d = first_error("a.nt",
                             "<http://x/a> <http://x/p> <http://x/b> .\n"
                             "<http://x/a> a <http://x/C> .\n");
  EXPECT_EQ(d.line, 2U);
  EXPECT_NE(d.message.find("'a' is Turtle"), std::string::npos) << d.message;
}

TEST(KnowledgeStrict, NTriplesRefusesPrefixedNames) {
  const auto d = first_error("p.nt", "ex:a <http://x/p> <http://x/b> .\n");
  EXPECT_EQ(d.line, 1U);
  EXPECT_NE(d.message.find("prefixed name 'ex:a'"), std::string::npos) << d.message;
}

TEST(KnowledgeStrict, NTriplesIsOneTriplePerLine) {
  auto d = first_error("two.nt",
                       "# two on one line\n<http://x/a> <http://x/p> \"1\" . "
                       "<http://x/a> <http://x/p> \"2\" .\n");
  EXPECT_EQ(d.line, 2U);
  EXPECT_NE(d.message.find("one triple per line"), std::string::npos) << d.message;
  d = first_error("split.nt", "<http://x/a>\n  <http://x/p> \"1\" .\n");
  EXPECT_EQ(d.line, 1U);
  EXPECT_NE(d.message.find("one whole triple per line"), std::string::npos) << d.message;
}

TEST(KnowledgeStrict, ValidNTriplesStillLoads) {
  TempDir dir;
  const auto file =
      dir.write("ok.nt",
                "# comment\n\n<http://x/a> <http://x/p> \"a \\\"q\\\" b\"@en-GB .\n"
                "_:b1 <http://x/p> \"1\"^^<http://www.w3.org/2001/XMLSchema#integer> . # c\n"
                "<http://x/a> <http://x/q> _:b1.\n");
  const auto kb = KnowledgeBase::load({file});
  EXPECT_EQ(kb.stats().asserted_triples, 3U);
}

// ---- UTF-8 ----------------------------------------------------------------------------------

TEST(KnowledgeStrict, OverlongUtf8IsRefusedInIrisAndLiterals) {
  // 0xC0 0xAF is an overlong '/', which serd and raptor both let through
  auto d = first_error("o.ttl",
                       "<http://x/a> <http://x/p> <http://x/\xC0\xAF"
                       "etc> .\n");
  EXPECT_EQ(d.line, 1U);
  EXPECT_NE(d.message.find("overlong"), std::string::npos) << d.message;
  d = first_error("o.nt", "<http://x/a> <http://x/p> \"a\xE0\x80\xAF\" .\n");
  EXPECT_NE(d.message.find("overlong"), std::string::npos) << d.message;
  d = first_error("o.rdf", std::string(kRdfOpen) +
                               "<rdf:Description rdf:about=\"http://x/a\">\n"
                               "<ex:p>\xC0\xAF</ex:p></rdf:Description>\n</rdf:RDF>\n");
  EXPECT_EQ(d.line, 4U);  // libxml2 refuses this one itself ("not proper UTF-8")
  EXPECT_FALSE(d.message.empty());
}

TEST(KnowledgeStrict, SurrogatesAndCodePointsPastUnicodeAreRefused) {
  auto d = first_error("s.ttl", "<http://x/a> <http://x/p> \"\\uD800\" .\n");
  EXPECT_NE(d.message.find("surrogate"), std::string::npos) << d.message;
  d = first_error("s2.ttl", "<http://x/a> <http://x/p> \"\xED\xA0\x80\" .\n");
  EXPECT_NE(d.message.find("surrogate"), std::string::npos) << d.message;
  d = first_error("big.ttl", "<http://x/a> <http://x/p> \"\xF4\x90\x80\x80\" .\n");
  EXPECT_NE(d.message.find("U+10FFFF"), std::string::npos) << d.message;
}

TEST(KnowledgeStrict, ValidUtf8Loads) {
  TempDir dir;
  const auto file = dir.write(
      "u.ttl", "<http://x/caf\xC3\xA9> <http://x/p> \"\xE2\x82\xAC \xF0\x9F\xA4\x96\" .\n");
  const auto kb = KnowledgeBase::load({file});
  EXPECT_NE(kb.find_iri("http://x/caf\xC3\xA9"), kNoTerm);
}

// ---- RDF/XML: raptor's warnings are errors --------------------------------------------------

TEST(KnowledgeStrict, UnknownRdfNamesAreErrors) {
  auto d = first_error("typo.rdf", std::string(kRdfOpen) +
                                       "<rdf:Description rdf:abuot=\"http://x/a\">"
                                       "<ex:p>v</ex:p></rdf:Description>\n</rdf:RDF>\n");
  EXPECT_EQ(d.line, 3U);
  EXPECT_NE(d.message.find("abuot"), std::string::npos) << d.message;
  d = first_error("elem.rdf", std::string(kRdfOpen) +
                                  "<rdf:Description rdf:about=\"http://x/a\">\n"
                                  "<rdf:foo>v</rdf:foo></rdf:Description>\n</rdf:RDF>\n");
  EXPECT_EQ(d.line, 4U);
  EXPECT_NE(d.message.find("rdf:foo"), std::string::npos) << d.message;
}

TEST(KnowledgeStrict, AboutEachIsAnError) {
  for (const char* attribute : {"aboutEach", "aboutEachPrefix"}) {
    const auto d =
        first_error("each.rdf", std::string(kRdfOpen) + "\n<rdf:Description rdf:" + attribute +
                                    "=\"http://x/a\"><ex:p>v</ex:p></rdf:Description>"
                                    "\n</rdf:RDF>\n");
    EXPECT_EQ(d.line, 4U) << attribute;
    EXPECT_NE(d.message.find("aboutEach"), std::string::npos) << d.message;
  }
}

TEST(KnowledgeStrict, RdfPrefixBoundToAnotherNamespaceIsAnError) {
  for (const char* ns :
       {"http://www.w3.org/1999/02/22-rdf-syntax-ns", "http://www.w3.org/2000/01/rdf-schema#"}) {
    const auto d = first_error(
        "ns.rdf", std::string("<?xml version=\"1.0\"?>\n<rdf:RDF\n  xmlns:rdf=\"") + ns +
                      "\" xmlns:ex=\"http://x/\">\n<rdf:Description rdf:about=\"http://x/a\">"
                      "<ex:p>v</ex:p></rdf:Description>\n</rdf:RDF>\n");
    EXPECT_EQ(d.line, 3U) << ns;
    EXPECT_NE(d.message.find("rdf: prefix is bound to"), std::string::npos) << d.message;
  }
}

TEST(KnowledgeStrict, AFileThatIsNotXmlIsNotRdfXml) {
  auto d = first_error("turtle.rdf", "@prefix ex: <http://x/> .\nex:a ex:p \"v\" .\n");
  EXPECT_EQ(d.line, 1U);
  EXPECT_NE(d.message.find("not XML"), std::string::npos) << d.message;
  d = first_error("page.xml", "<html><body>hello</body></html>\n");
  EXPECT_EQ(d.line, 1U);
  EXPECT_FALSE(d.message.empty());
}

TEST(KnowledgeStrict, OwlFunctionalSyntaxIsNamedAsUnsupported) {
  for (const char* name : {"f.owl", "f.ttl"}) {
    const auto d = first_error(name,
                               "# saved by Protégé\nPrefix(:=<http://x/>)\n"
                               "Ontology(<http://x/o>\nDeclaration(Class(:A))\n)\n");
    EXPECT_EQ(d.line, 1U) << name;
    EXPECT_EQ(d.message, "OWL functional syntax is not supported; save as RDF/XML or Turtle")
        << name;
  }
}
