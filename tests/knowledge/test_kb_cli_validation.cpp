// `kb set` accepts exactly what `kb check` accepts; journals land beside the store being
// changed; `kb check` never claims consistency without a verdict (issue #10).
#include <gtest/gtest.h>

#include <cstdlib>

#include <nlohmann/json.hpp>

#include "kb_test_support.hpp"
#include "support/run_cli.hpp"

using airet::testing::run_cli;
using namespace airet::knowledge::testing;

namespace {

// The fixture split as a user has it: the vocabulary in one folder, the store in another.
struct TwoFolders {
  TempDir dir;
  std::filesystem::path ontology = dir.path() / "ontology";
  std::filesystem::path store = dir.path() / "store";
  TwoFolders() {
    std::filesystem::create_directories(ontology);
    std::filesystem::create_directories(store);
    std::filesystem::copy_file(data("mini-tbox.ttl"), ontology / "tbox.ttl");
    std::filesystem::copy_file(data("mini-abox.ttl"), store / "abox.ttl");
  }
  std::uintmax_t journal_size(const std::filesystem::path& folder) const {
    const auto j = folder / "airet-updates.journal";
    return std::filesystem::exists(j) ? std::filesystem::file_size(j) : 0;
  }
};

}  // namespace

TEST(KbCliValidation, SetRefusesWhatCheckRefusesAndJournalsNothing) {
  TwoFolders kb;
  const std::string o = kb.ontology.string(), s = kb.store.string();
  ASSERT_EQ(run_cli({"kb", "check", "--no-dl", "--kb", o, "--kb", s}).status, 0);
  const std::vector<std::vector<std::string>> refused = {
      {"E_LeftArmTiago2", "valuePriorPlan", "5"},  // prior outside [0, 1]
      {"VacuumGripTiago2", "gripMinWidth", "-1"},  // negative quantity
      {"E_LeftArmTiago2", "valuePriorPlan", "-2147483649"},
      {"CerealBox1", "width", "NaN"},  // never a quantity
      {"CerealBox1", "width", "inf"},
      {"CerealBox1", "width", "0x1p3"},  // strtod reads hex floats
  };
  for (const auto& args : refused) {
    const auto r = run_cli({"kb", "set", "--kb", o, "--kb", s, args[0], args[1], args[2]});
    EXPECT_EQ(r.status, 1) << args[0] << ' ' << args[1] << ' ' << args[2] << '\n' << r.out << r.err;
    EXPECT_EQ(kb.journal_size(kb.store), 0U) << args[2];
  }
  EXPECT_EQ(kb.journal_size(kb.ontology), 0U);
  EXPECT_EQ(run_cli({"kb", "check", "--no-dl", "--kb", o, "--kb", s}).status, 0);
}

TEST(KbCliValidation, ClassPropertyClashIsRefused) {
  TwoFolders kb;
  const auto r = run_cli({"kb", "set", "--add", "--kb", kb.ontology.string(), "--kb",
                          kb.store.string(), "CerealBox1", "rdf:type", "airet:hasPart"});
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("both as a class"), std::string::npos) << r.err;
}

TEST(KbCliValidation, MinusInfIsAnInvalidValueNotAMissingOption) {
  TwoFolders kb;
  const auto r = run_cli({"kb", "set", "--kb", kb.ontology.string(), "--kb", kb.store.string(),
                          "CerealBox1", "width", "-inf"});
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("not a finite number"), std::string::npos) << r.err;
}

TEST(KbCliValidation, JournalLandsBesideTheStoreWhateverTheOrder) {
  for (bool store_first : {false, true}) {
    TwoFolders kb;
    const std::string o = kb.ontology.string(), s = kb.store.string();
    const auto r = store_first
                       ? run_cli({"kb", "set", "--kb", s, "--kb", o, "CerealBox1", "width", "0.3"})
                       : run_cli({"kb", "set", "--kb", o, "--kb", s, "CerealBox1", "width", "0.3"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(kb.journal_size(kb.ontology), 0U) << "journal in the vocabulary folder";
    EXPECT_GT(kb.journal_size(kb.store), 16U);
    // a later load replays it, and says so
    const auto show = run_cli({"kb", "show", "--kb", o, "--kb", s, "CerealBox1"});
    ASSERT_EQ(show.status, 0) << show.err;
    EXPECT_NE(show.out.find("\"0.3\""), std::string::npos) << show.out;
    EXPECT_NE(
        show.err.find("replayed 1 update(s) from " + (kb.store / "airet-updates.journal").string()),
        std::string::npos)
        << show.err;
  }
}

// The shipped vocabulary (the data directory's ontology/) never holds a journal: one left there
// by an older version is named and not read, and readers see the same state whatever the order
// of --kb (issue #17, "one knowledge state").
TEST(KbCliValidation, TheShippedVocabularyNeverHoldsAJournal) {
  TwoFolders kb;  // dir/ontology plays the shipped vocabulary: AIRET_DATA_DIR=dir
  std::filesystem::create_directories(kb.dir.path() / "worlds");
  ::setenv("AIRET_DATA_DIR", kb.dir.path().c_str(), 1);
  const std::string o = kb.ontology.string(), s = kb.store.string();
  ASSERT_EQ(run_cli({"kb", "set", "--kb", o, "--kb", s, "CerealBox1", "width", "0.3"}).status, 0);
  EXPECT_EQ(kb.journal_size(kb.ontology), 0U);
  std::filesystem::rename(kb.store / "airet-updates.journal",
                          kb.ontology / "airet-updates.journal");
  for (const auto& args : {std::vector<std::string>{"--kb", o, "--kb", s},
                           std::vector<std::string>{"--kb", s, "--kb", o}}) {
    auto command = std::vector<std::string>{"kb", "show"};
    command.insert(command.end(), args.begin(), args.end());
    command.push_back("CerealBox1");
    const auto show = run_cli(command);
    EXPECT_EQ(show.status, 0) << show.err;
    EXPECT_EQ(show.out.find("\"0.3\""), std::string::npos) << show.out;  // not replayed
    EXPECT_NE(show.err.find("ignored " + (kb.ontology / "airet-updates.journal").string()),
              std::string::npos)
        << show.err;
  }
  // kb set still writes beside the store, whatever the order of --kb.
  const auto set = run_cli({"kb", "set", "--kb", s, "--kb", o, "CerealBox1", "width", "0.31"});
  EXPECT_EQ(set.status, 0) << set.err;
  EXPECT_GT(kb.journal_size(kb.store), 16U);
  ::unsetenv("AIRET_DATA_DIR");
}

TEST(KbCliValidation, CheckWithoutAVerdictNeverSaysConsistent) {
  TwoFolders kb;
  TempDir tools;
  const auto crash = tools.write("crash.sh", "#!/bin/sh\nkill -SEGV $$\n");
  std::filesystem::permissions(crash, std::filesystem::perms::owner_all);
  const auto r = run_cli({"kb", "check", "--konclude", crash.string(), "--kb", kb.ontology.string(),
                          "--kb", kb.store.string()});
  EXPECT_EQ(r.out.find("consistent"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("no DL verdict: Konclude crashed with signal 11"), std::string::npos)
      << r.out;
  const auto j = run_cli({"kb", "check", "--json", "--konclude", crash.string(), "--kb",
                          kb.ontology.string(), "--kb", kb.store.string()});
  const auto doc = nlohmann::json::parse(j.out);
  EXPECT_TRUE(doc["dl"]["consistent"].is_null());
  EXPECT_EQ(doc["dl"]["reason"], "Konclude crashed with signal 11 (SIGSEGV)");
}

TEST(KbCliValidation, CheckOfAnEmptyFolderIsNoVerdict) {
  TempDir empty;
  empty.write("notes.txt", "nothing here\n");
  const auto j =
      run_cli({"kb", "check", "--json", "--konclude", "/bin/true", "--kb", empty.path().string()});
  const auto doc = nlohmann::json::parse(j.out);
  EXPECT_TRUE(doc["dl"]["consistent"].is_null());
  EXPECT_EQ(doc["dl"]["reason"], "nothing was loaded");
}
