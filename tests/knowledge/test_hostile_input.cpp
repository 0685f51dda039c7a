// Safety: hostile RDF/XML never gets a file opened, never expands without bound, never crashes
// the parser (issue #10, "Safety").
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "kb_test_support.hpp"

using namespace airet::knowledge;
using namespace airet::knowledge::testing;

namespace {

const char* kRdfOpen =
    "<rdf:RDF xmlns:rdf=\"http://www.w3.org/1999/02/22-rdf-syntax-ns#\" xmlns:ex=\"http://x/\">\n";

std::vector<Diagnostic> errors_of(const std::filesystem::path& file) {
  LoadOptions options;
  options.throw_on_error = false;
  const auto kb = KnowledgeBase::load({file}, options);
  std::vector<Diagnostic> out;
  for (const auto& d : kb.diagnostics())
    if (d.severity == Severity::Error) out.push_back(d);
  return out;
}

// Watches a FIFO: if anyone opens it for reading, a non-blocking open for writing succeeds; the
// watcher then closes it at once, which gives the reader end-of-file, so the loader can never
// block on it and the test can never hang.
class FifoWatch {
 public:
  explicit FifoWatch(std::filesystem::path fifo) : fifo_(std::move(fifo)) {
    EXPECT_EQ(::mkfifo(fifo_.c_str(), 0600), 0);
    thread_ = std::thread([this] {
      while (!stop_) {
        const int fd = ::open(fifo_.c_str(), O_WRONLY | O_NONBLOCK);
        if (fd >= 0) {
          opened_ = true;
          ::close(fd);
        }
        std::this_thread::sleep_for(std::chrono::microseconds(200));
      }
    });
  }
  ~FifoWatch() { finish(); }
  bool finish() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
    return opened_;
  }

 private:
  std::filesystem::path fifo_;
  std::atomic<bool> stop_{false}, opened_{false};
  std::thread thread_;
};

}  // namespace

TEST(KnowledgeHostile, ExternalParameterEntityIsNeverOpened) {
  TempDir dir;
  FifoWatch watch(dir.path() / "x.dtd");
  const auto file = dir.write("pe.rdf",
                              "<?xml version=\"1.0\"?>\n<!DOCTYPE rdf:RDF [\n"
                              "<!ENTITY % x SYSTEM \"file://" +
                                  (dir.path() / "x.dtd").string() + "\">\n%x;\n]>\n" + kRdfOpen +
                                  "<rdf:Description rdf:about=\"http://x/a\">"
                                  "<ex:p>v</ex:p></rdf:Description>\n</rdf:RDF>\n");
  const auto errors = errors_of(file);
  EXPECT_FALSE(watch.finish()) << "the loader opened the external parameter entity";
  ASSERT_FALSE(errors.empty());
  EXPECT_EQ(errors[0].file, file.string());
  EXPECT_EQ(errors[0].line, 3U);
  EXPECT_NE(errors[0].message.find("parameter entity"), std::string::npos) << errors[0].message;
}

TEST(KnowledgeHostile, ExternalGeneralEntityIsRefusedWithItsLine) {
  TempDir dir;
  FifoWatch watch(dir.path() / "secret");
  const auto file = dir.write("ge.rdf",
                              "<?xml version=\"1.0\"?>\n<!DOCTYPE rdf:RDF [\n"
                              "<!ENTITY ok \"http://x/\">\n<!ENTITY leak SYSTEM \"file://" +
                                  (dir.path() / "secret").string() + "\">\n]>\n" + kRdfOpen +
                                  "<rdf:Description rdf:about=\"&ok;a\"><ex:p>&leak;</ex:p>"
                                  "</rdf:Description>\n</rdf:RDF>\n");
  const auto errors = errors_of(file);
  EXPECT_FALSE(watch.finish());
  ASSERT_FALSE(errors.empty());
  EXPECT_EQ(errors[0].line, 4U);
  EXPECT_NE(errors[0].message.find("external entity 'leak'"), std::string::npos)
      << errors[0].message;
}

TEST(KnowledgeHostile, ExternalDtdSubsetIsIgnoredNotOpened) {
  TempDir dir;
  FifoWatch watch(dir.path() / "rdf.dtd");
  const auto file =
      dir.write("dtd.rdf", "<?xml version=\"1.0\"?>\n<!DOCTYPE rdf:RDF SYSTEM \"" +
                               (dir.path() / "rdf.dtd").string() + "\">\n" + kRdfOpen +
                               "<rdf:Description rdf:about=\"http://x/a\">"
                               "<ex:p>v</ex:p></rdf:Description>\n</rdf:RDF>\n");
  const auto kb = KnowledgeBase::load({file});
  EXPECT_FALSE(watch.finish());
  EXPECT_EQ(kb.stats().asserted_triples, 1U);
}

TEST(KnowledgeHostile, BillionLaughsIsRefused) {
  std::string doc = "<?xml version=\"1.0\"?>\n<!DOCTYPE rdf:RDF [\n<!ENTITY l0 \"lol\">\n";
  for (int i = 1; i < 10; ++i) {
    doc += "<!ENTITY l" + std::to_string(i) + " \"";
    for (int k = 0; k < 10; ++k) doc += "&l" + std::to_string(i - 1) + ";";
    doc += "\">\n";
  }
  doc += std::string("]>\n") + kRdfOpen +
         "<rdf:Description rdf:about=\"http://x/a\"><ex:p>&l9;</ex:p></rdf:Description>\n"
         "</rdf:RDF>\n";
  TempDir dir;
  const auto errors = errors_of(dir.write("laughs.rdf", doc));
  ASSERT_FALSE(errors.empty());
  EXPECT_EQ(errors[0].line, 15U);
  EXPECT_NE(errors[0].message.find("expand"), std::string::npos) << errors[0].message;
}

TEST(KnowledgeHostile, QuadraticEntityBlowUpIsRefused) {
  // One 100 kB entity referenced 100 000 times: 10 GB for libxml2, which does not stop it.
  std::string doc = "<?xml version=\"1.0\"?>\n<!DOCTYPE rdf:RDF [\n<!ENTITY a \"" +
                    std::string(100000, 'A') + "\">\n]>\n" + kRdfOpen +
                    "<rdf:Description rdf:about=\"http://x/a\"><ex:p>";
  for (int i = 0; i < 100000; ++i) doc += "&a;";
  doc += "</ex:p></rdf:Description>\n</rdf:RDF>\n";
  TempDir dir;
  const auto errors = errors_of(dir.write("quad.rdf", doc));
  ASSERT_FALSE(errors.empty());
  EXPECT_EQ(errors[0].line, 6U);
  EXPECT_NE(errors[0].message.find("expand"), std::string::npos) << errors[0].message;
}

TEST(KnowledgeHostile, LongXmlLangIsRefusedNotCrashing) {
  TempDir dir;
  for (std::size_t length : {65U, 256U, 300U, 5000U}) {
    const auto file = dir.write("lang.rdf", std::string("<?xml version=\"1.0\"?>\n") + kRdfOpen +
                                                "<rdf:Description rdf:about=\"http://x/a\">\n"
                                                "  <ex:p xml:lang=\"" +
                                                std::string(length, 'a') +
                                                "\">v</ex:p>\n"
                                                "</rdf:Description>\n</rdf:RDF>\n");
    const auto errors = errors_of(file);
    ASSERT_FALSE(errors.empty()) << length;
    EXPECT_EQ(errors[0].line, 4U);
    EXPECT_NE(errors[0].message.find("language tag"), std::string::npos) << errors[0].message;
  }
}

TEST(KnowledgeHostile, InheritedXmlLangOnTheRootIsCheckedToo) {
  TempDir dir;
  const auto file = dir.write(
      "root.rdf",
      "<?xml version=\"1.0\"?>\n<rdf:RDF xml:lang=\"" + std::string(400, 'x') +
          "\" xmlns:rdf=\"http://www.w3.org/1999/02/22-rdf-syntax-ns#\" xmlns:ex=\"http://x/\">\n"
          "<rdf:Description rdf:about=\"http://x/a\"><ex:p>v</ex:p></rdf:Description>\n"
          "</rdf:RDF>\n");
  const auto errors = errors_of(file);
  ASSERT_FALSE(errors.empty());
  EXPECT_EQ(errors[0].line, 2U);
}

TEST(KnowledgeHostile, ValidLanguageTagsStillLoad) {
  TempDir dir;
  const auto file = dir.write("ok.rdf", std::string("<?xml version=\"1.0\"?>\n") + kRdfOpen +
                                            "<rdf:Description rdf:about=\"http://x/a\">"
                                            "<ex:p xml:lang=\"en-GB\">colour</ex:p>"
                                            "<ex:q xml:lang=\"\">none</ex:q>"
                                            "<ex:r xml:lang=\"zh-Hant-TW\">x</ex:r>"
                                            "</rdf:Description>\n</rdf:RDF>\n");
  const auto kb = KnowledgeBase::load({file});
  // raptor writes language tags in lower case
  EXPECT_EQ(kb.term(kb.object(kb.find_iri("http://x/a"), kb.find_iri("http://x/p"))).language,
            "en-gb");
}

TEST(KnowledgeHostile, LongTurtleLanguageTagIsRefusedToo) {
  TempDir dir;
  const auto file =
      dir.write("lang.ttl", "<http://x/a> <http://x/p> \"v\"@" + std::string(300, 'a') + " .\n");
  const auto errors = errors_of(file);
  ASSERT_FALSE(errors.empty());
  EXPECT_EQ(errors[0].line, 1U);
  EXPECT_NE(errors[0].message.find("language tag"), std::string::npos) << errors[0].message;
}

TEST(KnowledgeHostile, MarkupHiddenInAnEntityValueIsRefused) {
  // The element (with a tag that would overflow raptor) appears only where &e; is expanded.
  TempDir dir;
  const auto file = dir.write(
      "entity.rdf",
      "<?xml version=\"1.0\"?>\n<!DOCTYPE rdf:RDF [\n<!ENTITY e \"<ex:p xml:lang='" +
          std::string(300, 'a') + "'>v</ex:p>\">\n]>\n" + kRdfOpen +
          "<rdf:Description rdf:about=\"http://x/a\">&e;</rdf:Description>\n</rdf:RDF>\n");
  const auto errors = errors_of(file);
  ASSERT_FALSE(errors.empty());
  EXPECT_EQ(errors[0].line, 3U);
  EXPECT_NE(errors[0].message.find("markup"), std::string::npos) << errors[0].message;
}

TEST(KnowledgeHostile, OnlyUtf8EncodingsAreRead) {
  // In UTF-7, "+ADw-" is '<': markup the byte scan could not see.
  TempDir dir;
  const auto utf7 =
      dir.write("utf7.rdf", std::string("<?xml version=\"1.0\" encoding=\"UTF-7\"?>\n") + kRdfOpen +
                                "</rdf:RDF>\n");
  const auto errors = errors_of(utf7);
  ASSERT_FALSE(errors.empty());
  EXPECT_EQ(errors[0].line, 1U);
  EXPECT_NE(errors[0].message.find("UTF-8"), std::string::npos) << errors[0].message;
  const auto utf8 =
      dir.write("utf8.rdf", std::string("<?xml version=\"1.0\" encoding=\"utf-8\"?>\n") + kRdfOpen +
                                "</rdf:RDF>\n");
  EXPECT_TRUE(errors_of(utf8).empty());
}
