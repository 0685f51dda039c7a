#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <set>

#include "kb_test_support.hpp"

using namespace airet::knowledge;
using namespace airet::knowledge::testing;

namespace {

std::set<std::string> all_facts(const KnowledgeBase& kb) {
  std::set<std::string> out;
  kb.for_each_fact([&](const Fact& f) {
    out.insert(kb.display(f.triple.subject) + " " + kb.display(f.triple.predicate) + " " +
               kb.display(f.triple.object) + (f.origin == Origin::Inferred ? " (inferred)" : ""));
  });
  return out;
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

TEST(KnowledgeJournal, ReloadReproducesTheStateExactly) {
  TempDir dir;
  const auto journal = dir.path() / "kb.journal";
  std::set<std::string> expected;
  {
    auto kb = load_mini();
    kb.open_journal(journal);
    kb.set(kb.require("CerealBox1"), kb.require("airet:width"), Value::number(0.21));
    kb.add(kb.require("LeftArmTiago2"), kb.require("hasComponent"),
           Value::resource(kb.iri(lab_iri("Battery \"A\"\n"))));  // escapes survive
    kb.set(kb.require("LeftArmTiago2"), kb.require("airet:side"), Value::text("le\"ft\n"));
    kb.remove(kb.require("RightArmTiago2"), kb.require("hasGripper"),
              Value::resource(kb.require("ServoGripRightTiago2")));
    kb.clear(kb.require("YoghurtBottle1"), kb.require("airet:depth"));
    expected = all_facts(kb);
  }
  LoadOptions options;
  options.journal = journal;
  const auto reloaded =
      KnowledgeBase::load({data("mini-tbox.ttl"), data("mini-abox.ttl")}, options);
  EXPECT_EQ(all_facts(reloaded), expected);
  EXPECT_EQ(reloaded.version(), 5U);
  EXPECT_DOUBLE_EQ(*reloaded.number(reloaded.require("CerealBox1"), reloaded.require("width")),
                   0.21);
}

TEST(KnowledgeJournal, TornLastRecordIsIgnoredAndCutOff) {
  TempDir dir;
  const auto journal = dir.path() / "kb.journal";
  {
    auto kb = load_mini();
    kb.open_journal(journal);
    kb.set(kb.require("CerealBox1"), kb.require("airet:width"), Value::number(0.21));
    kb.set(kb.require("CerealBox1"), kb.require("airet:width"), Value::number(0.22));
  }
  // Simulate a crash in the middle of writing the second record.
  const std::string text = slurp(journal);
  std::filesystem::resize_file(journal, text.size() - 10);
  {
    auto kb = load_mini();
    kb.open_journal(journal);
    EXPECT_DOUBLE_EQ(*kb.number(kb.require("CerealBox1"), kb.require("width")), 0.21);
    ASSERT_FALSE(kb.diagnostics().empty());
    EXPECT_NE(kb.diagnostics().back().message.find("torn"), std::string::npos);
    // the journal keeps working after the cut
    kb.set(kb.require("CerealBox1"), kb.require("airet:width"), Value::number(0.23));
  }
  auto kb = load_mini();
  kb.open_journal(journal);
  EXPECT_DOUBLE_EQ(*kb.number(kb.require("CerealBox1"), kb.require("width")), 0.23);
  EXPECT_EQ(kb.version(), 2U);
  EXPECT_TRUE(kb.diagnostics().empty());
}

// A reader (kb show, reason, run) replays a journal but never writes it: the torn record is
// reported and left for the writer, and nothing else about the file changes.
TEST(KnowledgeJournal, ReplayOnlyReadsATornJournal) {
  TempDir dir;
  const auto journal = dir.path() / "kb.journal";
  {
    auto kb = load_mini();
    kb.open_journal(journal);
    kb.set(kb.require("CerealBox1"), kb.require("airet:width"), Value::number(0.21));
    kb.set(kb.require("CerealBox1"), kb.require("airet:width"), Value::number(0.22));
  }
  std::filesystem::resize_file(journal, slurp(journal).size() - 10);
  const std::string torn = slurp(journal);
  {
    auto kb = load_mini();
    EXPECT_EQ(kb.replay_journal(journal), 1U);
    EXPECT_DOUBLE_EQ(*kb.number(kb.require("CerealBox1"), kb.require("width")), 0.21);
    ASSERT_FALSE(kb.diagnostics().empty());
    EXPECT_NE(kb.diagnostics().back().message.find("torn"), std::string::npos);
    EXPECT_NE(kb.diagnostics().back().message.find("left as it is"), std::string::npos);
    EXPECT_FALSE(kb.journal_path().has_value());
  }
  EXPECT_EQ(slurp(journal), torn);  // not cut, not appended to
  // A journal that does not exist is not created by a reader.
  auto kb = load_mini();
  EXPECT_EQ(kb.replay_journal(dir.path() / "absent.journal"), 0U);
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "absent.journal"));
  // The writer cuts it.
  kb.open_journal(journal);
  EXPECT_LT(slurp(journal).size(), torn.size());
}

TEST(KnowledgeJournal, BadChecksumOnLastRecordIsTornButEarlierIsCorruption) {
  TempDir dir;
  const auto journal = dir.path() / "kb.journal";
  {
    auto kb = load_mini();
    kb.open_journal(journal);
    kb.set(kb.require("CerealBox1"), kb.require("airet:width"), Value::number(0.21));
    kb.set(kb.require("CerealBox1"), kb.require("airet:width"), Value::number(0.22));
  }
  std::string text = slurp(journal);
  const auto second_line = text.find('\n') + 1;
  text[second_line + 20] ^= 1;  // flip a bit inside the first record
  std::ofstream(journal, std::ios::binary) << text;
  auto kb = load_mini();
  try {
    kb.open_journal(journal);
    FAIL() << "corruption accepted";
  } catch (const KnowledgeError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(journal.string() + ":2: ", 0), 0U) << e.what();
  }
}

TEST(KnowledgeJournal, NotAJournalIsRejected) {
  TempDir dir;
  const auto file = dir.write("kb.journal", "hello\n");
  auto kb = load_mini();
  EXPECT_THROW(kb.open_journal(file), KnowledgeError);
}

// The child acknowledges each update on a pipe after set() returns; the parent kills it with
// SIGKILL at an arbitrary point and then checks that every acknowledged update is in the reloaded
// state.
TEST(KnowledgeJournal, KillDuringUpdatesLosesNothingAcknowledged) {
  TempDir dir;
  const auto journal = dir.path() / "kb.journal";
  int pipe_fds[2];
  ASSERT_EQ(::pipe(pipe_fds), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::close(pipe_fds[0]);
    auto kb = load_mini();
    kb.open_journal(journal);
    const TermId box = kb.require("CerealBox1"), width = kb.require("airet:width");
    for (std::uint32_t i = 1;; ++i) {
      kb.set(box, width, Value::integer(i));
      if (::write(pipe_fds[1], &i, sizeof i) != sizeof i) ::_exit(2);
    }
  }
  ::close(pipe_fds[1]);
  std::uint32_t acknowledged = 0, value = 0;
  while (acknowledged < 40 && ::read(pipe_fds[0], &value, sizeof value) == sizeof value)
    acknowledged = value;
  ::kill(child, SIGKILL);
  // acknowledgements already in the pipe count too
  while (::read(pipe_fds[0], &value, sizeof value) == sizeof value) acknowledged = value;
  ::close(pipe_fds[0]);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  ASSERT_GE(acknowledged, 40U);

  auto kb = load_mini();
  kb.open_journal(journal);
  const double width = *kb.number(kb.require("CerealBox1"), kb.require("airet:width"));
  // The update in flight when the kill came may or may not be there; none before it is lost.
  EXPECT_GE(width, static_cast<double>(acknowledged));
  EXPECT_LE(width, static_cast<double>(acknowledged) + 1);
  EXPECT_GE(kb.version(), acknowledged);
}

TEST(KnowledgeJournal, SaveTurtleIsAtomicAndReloadsToTheSameGraph) {
  TempDir dir;
  auto kb = load_mini();
  kb.set(kb.require("CerealBox1"), kb.require("airet:width"), Value::number(0.5));
  const auto out = dir.path() / "snapshot.ttl";
  kb.save_turtle(out);
  EXPECT_FALSE(std::filesystem::exists(out.string() + ".tmp"));
  const auto again = KnowledgeBase::load({out});
  EXPECT_EQ(all_facts(again), all_facts(kb));
}
