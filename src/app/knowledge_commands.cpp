// `airet kb check|show|set|stats` and `airet bench kb`: parse, call the knowledge room, print.
#include <fcntl.h>
#include <malloc.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <tuple>

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "airet/knowledge/knowledge.hpp"
#include "airet/knowledge/update_text.hpp"
#ifdef AIRET_HAS_REASONER
#include "airet/reasoner/model_check.hpp"
#endif
#include "airet/testkit/latency.hpp"
#include "airet/testkit/synthetic.hpp"
#include "airet/testkit/timer.hpp"
#include "command.hpp"
#include "kb_loading.hpp"
#include "remote.hpp"

namespace airet::app {

namespace {

namespace fs = std::filesystem;
namespace kn = airet::knowledge;
using testkit::Latency;
using testkit::machine_description;
using testkit::measure;
using testkit::print_latencies;

struct KbArgs {
  std::vector<std::string> paths;
  std::vector<std::string> catalogs;
  std::string journal;
  bool json = false;
  std::string server;  // kb show|set: ask airetd instead
};

// With positional arguments after the options, --kb takes one path per occurrence (repeat it);
// otherwise it also takes several paths at once.
void add_kb_options(CLI::App* cmd, KbArgs& args, bool has_positionals = false) {
  auto* kb = cmd->add_option("--kb", args.paths,
                             "Ontology/store files or folders (Turtle, N-Triples, RDF/XML); "
                             "repeat for several");
  if (has_positionals)
    kb->expected(1)->allow_extra_args(false)->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cmd->add_option("--catalog", args.catalogs, "Protégé catalog-v001.xml for owl:imports");
  cmd->add_option("--journal", args.journal,
                  "Update journal (default: the journal of the --kb path that describes NAME: "
                  "<folder>/airet-updates.journal or <file>.journal)");
  cmd->add_flag("--json", args.json, "Print one JSON document on stdout");
}

kn::KnowledgeBase load(const KbArgs& args, bool collect_errors,
                       const std::optional<fs::path>& skip = std::nullopt, bool announce = true) {
  if (args.paths.empty()) throw CLI::RequiredError("--kb");
  return load_with_journals(std::vector<fs::path>(args.paths.begin(), args.paths.end()),
                            std::vector<fs::path>(args.catalogs.begin(), args.catalogs.end()),
                            args.journal, collect_errors, skip, announce);
}

// Where `kb set` journals an update of `subject`: --journal, else update_journal_for()
// (kb_loading.hpp): the store that describes it, whatever the order of --kb.
fs::path update_journal(const KbArgs& args, const kn::KnowledgeBase& kb, kn::TermId subject) {
  if (!args.journal.empty()) return args.journal;
  if (auto j = update_journal_for(std::vector<fs::path>(args.paths.begin(), args.paths.end()), kb,
                                  subject))
    return *j;
  throw kn::KnowledgeError(kb.display(subject) +
                           " is not described in any --kb store path (the shipped vocabulary "
                           "never holds a journal), so the store it belongs to is unknown: give "
                           "--journal FILE");
}

// What `kb check` reports without a DL reasoner: the knowledge room's RDF/OWL checks plus, when
// the reasoner is built, Airet's rules about grippers, products and prior nodes.
std::vector<kn::Diagnostic> store_checks(const kn::KnowledgeBase& kb) {
#ifdef AIRET_HAS_REASONER
  return reasoner::check_store(kb);
#else
  return kb.validate();
#endif
}

std::string severity_name(kn::Severity s) {
  return kn::to_string(s);
}

nlohmann::json diagnostic_json(const kn::Diagnostic& d) {
  return {{"severity", severity_name(d.severity)},
          {"file", d.file},
          {"line", d.line},
          {"check", d.check},
          {"message", d.message}};
}

std::string value_text(const kn::KnowledgeBase& kb, kn::TermId id) {
  const auto& t = kb.term(id);
  if (t.kind == kn::TermKind::Literal) return t.text;
  if (t.kind == kn::TermKind::Iri) return std::string(kb.local_name(id));
  return kb.display(id);
}

// ---- kb check ---------------------------------------------------------------------------------

void add_check(Commands& commands, CLI::App* kb_cmd) {
  auto args = std::make_shared<KbArgs>();
  auto no_dl = std::make_shared<bool>(false);
  auto konclude = std::make_shared<std::string>("/usr/bin/Konclude");
  auto timeout_s = std::make_shared<double>(30.0);
  CLI::App* cmd = commands.add(
      kb_cmd, "check",
      "Validate: syntax, undeclared terms, datatypes, class/property clashes; Airet's rules "
      "(dimensions, priors, prior cycles, action types that do not fit their gripper); and OWL DL "
      "consistency through Konclude");
  if (cmd == nullptr) return;
  add_kb_options(cmd, *args);
  cmd->add_flag("--no-dl", *no_dl, "Skip the Konclude DL check");
  cmd->add_option("--konclude", *konclude, "Path of the Konclude binary");
  cmd->add_option("--timeout", *timeout_s, "Konclude timeout in seconds");
  cmd->callback([=] {
    const auto kb = load(*args, true);
    auto diagnostics = store_checks(kb);
    kn::DlCheckResult dl;
    if (!*no_dl) {
      kn::DlCheckOptions options;
      options.konclude = *konclude;
      options.timeout = std::chrono::milliseconds(static_cast<long>(*timeout_s * 1000));
      dl = kn::dl_check(kb, options);
      // Konclude names nothing when it finds the store inconsistent; a value outside its
      // property's datatype (a bare 0.15 for an xsd:double) is the usual cause, and our own
      // check has already named it at its line: point there.
      const auto datatype_error =
          std::find_if(diagnostics.begin(), diagnostics.end(), [](const kn::Diagnostic& d) {
            return d.severity == kn::Severity::Error && d.check == "datatype";
          });
      if (dl.ran && !dl.consistent && datatype_error != diagnostics.end())
        for (auto& d : dl.diagnostics)
          if (d.severity == kn::Severity::Error &&
              d.message.find("inconsistent") != std::string::npos)
            d.message +=
                fmt::format("; likely caused by the datatype error at {}:{} ({})",
                            datatype_error->file, datatype_error->line, datatype_error->message);
      diagnostics.insert(diagnostics.end(), dl.diagnostics.begin(), dl.diagnostics.end());
    }
    const bool failed = kn::has_errors(diagnostics);
    const auto stats = kb.stats();
    // The messages go to stderr with --json too (the one error model: the document on stdout,
    // the human message on stderr).
    for (const auto& d : diagnostics) std::cerr << d.to_string() << '\n';
    if (args->json) {
      nlohmann::json doc{{"ok", !failed},
                         {"files", nlohmann::json::array()},
                         {"asserted_triples", stats.asserted_triples},
                         {"inferred_triples", stats.inferred_triples},
                         {"diagnostics", nlohmann::json::array()}};
      for (const auto& f : kb.loaded_files()) doc["files"].push_back(f.string());
      for (const auto& d : diagnostics) doc["diagnostics"].push_back(diagnostic_json(d));
      const auto error = std::find_if(diagnostics.begin(), diagnostics.end(), [](const auto& d) {
        return d.severity == kn::Severity::Error;
      });
      if (error != diagnostics.end())  // the one error shape of --json (json_error.hpp)
        doc["error"] = error_member("knowledge", error->message,
                                    SourceLocation{error->file, static_cast<int>(error->line), 0});
      doc["dl"] = {
          {"checked", !*no_dl},
          {"reasoner_available", dl.reasoner_available},
          {"ran", dl.ran},
          {"consistent", dl.ran ? nlohmann::json(dl.consistent) : nlohmann::json()},
          {"reason", dl.ran ? std::string()
                            : (*no_dl ? std::string("skipped (--no-dl)") : dl.no_verdict_reason)},
          {"unsatisfiable_classes", dl.unsatisfiable_classes},
          {"elapsed_ms", dl.elapsed_ms}};
      std::cout << doc.dump(2) << '\n';
    } else {
      std::size_t errors = 0, warnings = 0;
      for (const auto& d : diagnostics) {
        errors += d.severity == kn::Severity::Error;
        warnings += d.severity == kn::Severity::Warning;
      }
      std::cout << fmt::format(
          "{} file(s), {} asserted + {} inferred triples: {} error(s), {} "
          "warning(s)",
          kb.loaded_files().size(), stats.asserted_triples, stats.inferred_triples, errors,
          warnings);
      if (*no_dl)
        std::cout << "; DL check skipped";
      else if (!dl.reasoner_available)
        std::cout << "; Konclude not installed, DL check skipped";
      else if (dl.ran)
        std::cout << (dl.consistent ? "; consistent (Konclude)" : "; INCONSISTENT (Konclude)");
      else
        std::cout << "; no DL verdict: " << dl.no_verdict_reason;
      std::cout << '\n';
    }
    if (failed) throw ExitStatus{1};
  });
}

// ---- kb show ----------------------------------------------------------------------------------

void add_show(Commands& commands, CLI::App* kb_cmd) {
  auto args = std::make_shared<KbArgs>();
  auto name = std::make_shared<std::string>();
  CLI::App* cmd = commands.add(
      kb_cmd, "show", "What is known about an individual (or class); inferred facts are marked");
  if (cmd == nullptr) return;
  add_kb_options(cmd, *args, true);
  cmd->add_option("NAME", *name, "Local name, prefixed name or full IRI")->required();
  cmd->add_option("--server", args->server, "Ask a running airetd (http://HOST:PORT) instead");
  cmd->callback([=] {
    if (!args->server.empty())
      throw ExitStatus{
          remote({args->server, "GET", "/v1/knowledge/" + path_segment(*name), "", args->json})};
    const auto kb = load(*args, false);
    const kn::TermId subject = kb.require(*name);
    auto facts = kb.facts_about(subject);
    std::sort(facts.begin(), facts.end(), [&](const kn::Fact& a, const kn::Fact& b) {
      return std::tuple(a.origin, kb.display(a.triple.predicate), kb.display(a.triple.object)) <
             std::tuple(b.origin, kb.display(b.triple.predicate), kb.display(b.triple.object));
    });
    const auto most_specific = kb.most_specific_types(subject);
    if (args->json) {
      nlohmann::json doc{{"name", std::string(kb.local_name(subject))},
                         {"iri", kb.term(subject).text},
                         {"most_specific_types", nlohmann::json::array()},
                         {"facts", nlohmann::json::array()}};
      for (auto t : most_specific)
        doc["most_specific_types"].push_back(std::string(kb.local_name(t)));
      for (const auto& f : facts) {
        nlohmann::json fact{{"property", kb.display(f.triple.predicate)},
                            {"value", value_text(kb, f.triple.object)},
                            {"term", kb.display(f.triple.object)},
                            {"inferred", f.origin == kn::Origin::Inferred}};
        if (auto loc = kb.location(f.triple))
          fact["source"] = loc->file + ":" + std::to_string(loc->line);
        doc["facts"].push_back(fact);
      }
      std::cout << doc.dump(2) << '\n';
      return;
    }
    std::cout << kb.display(subject) << "  <" << kb.term(subject).text << ">\n";
    std::cout << "most specific types:";
    for (auto t : most_specific) std::cout << ' ' << kb.display(t);
    std::cout << "\n";
    for (const auto& f : facts)
      std::cout << fmt::format("  {} {:<28} {}\n",
                               f.origin == kn::Origin::Inferred ? "[inferred]" : "          ",
                               kb.display(f.triple.predicate), kb.display(f.triple.object));
    std::cout << fmt::format(
        "{} asserted, {} inferred\n",
        std::count_if(facts.begin(), facts.end(),
                      [](const kn::Fact& f) { return f.origin == kn::Origin::Asserted; }),
        std::count_if(facts.begin(), facts.end(),
                      [](const kn::Fact& f) { return f.origin == kn::Origin::Inferred; }));
  });
}

// ---- kb set ----------------------------------------------------------------------------------

void add_set(Commands& commands, CLI::App* kb_cmd) {
  auto args = std::make_shared<KbArgs>();
  auto name = std::make_shared<std::string>();
  auto property = std::make_shared<std::string>();
  auto value = std::make_shared<std::string>();
  auto add_only = std::make_shared<bool>(false);
  auto remove = std::make_shared<bool>(false);
  CLI::App* cmd = commands.add(
      kb_cmd, "set",
      "Persisted update: replace the values of NAME PROPERTY by VALUE (journalled, fsync'd)");
  if (cmd == nullptr) return;
  add_kb_options(cmd, *args, true);
  cmd->add_option("NAME", *name, "Subject: local name, prefixed name or full IRI")->required();
  cmd->add_option("PROPERTY", *property, "Property: local, prefixed or full IRI")->required();
  // Not required: a VALUE such as "-inf" or "-nan" looks like the short option -i / -n to CLI11;
  // hidden options catch those so that the value is refused as a value (exit 1), not as usage.
  cmd->add_option("VALUE", *value, "A name for object properties, else a literal");
  auto negative_word = std::make_shared<std::string>();
  for (const char letter : {'i', 'I', 'n', 'N'})
    cmd->add_option_function<std::string>(
           std::string("-") + letter,
           [negative_word, letter](const std::string& rest) {
             *negative_word = std::string("-") + letter + rest;
           },
           "")
        ->group("");
  cmd->add_flag("--add", *add_only, "Add the value, keeping the existing ones");
  cmd->add_flag("--remove", *remove, "Remove this value");
  cmd->add_option("--server", args->server, "Send the update to a running airetd instead");
  cmd->callback([=] {
    if (value->empty()) *value = *negative_word;
    if (value->empty() || (!negative_word->empty() && *value != *negative_word)) {
      std::cerr << "airet kb set: expected NAME PROPERTY VALUE\n";
      throw ExitStatus{2};
    }
    if (!args->server.empty()) {
      const nlohmann::json body{{"value", *value},
                                {"mode", *remove ? "remove" : (*add_only ? "add" : "set")}};
      throw ExitStatus{
          remote({args->server, "PUT",
                  "/v1/knowledge/" + path_segment(*name) + "/" + path_segment(*property),
                  body.dump(), args->json})};
    }
    // One validation, before anything is journalled: the update is tried on a copy loaded
    // without a journal open for writing, and refused if `kb check` would then report an error
    // that it does not report today (the DL check is left to `kb check`: it takes seconds).
    fs::path journal;
    {
      auto trial = load(*args, false, std::nullopt, false);  // the real load below announces
      const kn::TermId subject = trial.require(*name);
      const kn::TermId prop = trial.require(*property);
      const kn::Value v = parse_value(trial, prop, *value);
      journal = update_journal(*args, trial, subject);
      const auto before = store_checks(trial);
      if (*remove)
        (void)trial.remove(subject, prop, v);
      else if (*add_only)
        trial.add(subject, prop, v);
      else
        trial.set(subject, prop, v);
      const auto refused = new_errors(before, store_checks(trial));
      if (!refused.empty()) {
        for (const auto& d : refused) std::cerr << d.to_string() << '\n';
        std::cerr << "airet: refused: " << *name << ' ' << *property << ' ' << *value
                  << " would make `airet kb check` fail; nothing was written\n";
        throw ExitStatus{1};
      }
    }
    auto kb = load(*args, false, journal);
    const auto replayed_from = kb.version();
    kb.open_journal(journal);
    if (kb.version() > replayed_from)
      std::cerr << "airet: replayed " << kb.version() - replayed_from << " update(s) from "
                << journal.string() << " (delete it to return to the files as written)\n";
    const kn::TermId subject = kb.require(*name);
    const kn::TermId prop = kb.require(*property);
    const kn::Value v = parse_value(kb, prop, *value);
    const auto before = kb.version();
    bool removed = false;
    if (*remove)
      removed = kb.remove(subject, prop, v);
    else if (*add_only)
      kb.add(subject, prop, v);
    else
      kb.set(subject, prop, v);
    const bool changed = kb.version() != before;
    if (args->json) {
      nlohmann::json doc{{"subject", kb.display(subject)},
                         {"property", kb.display(prop)},
                         {"value", *value},
                         {"changed", changed},
                         {"version", kb.version()},
                         {"journal", kb.journal_path()->string()}};
      std::cout << doc.dump(2) << '\n';
    } else {
      std::cout << (changed ? "updated " : "unchanged ") << kb.display(subject) << ' '
                << kb.display(prop) << ' ' << *value << " (journal " << kb.journal_path()->string()
                << ")\n";
    }
    if (*remove && !removed) {
      std::cerr << "airet: " << kb.display(subject) << ' ' << kb.display(prop) << ' ' << *value
                << " is not an asserted fact\n";
      throw ExitStatus{1};
    }
  });
}

// ---- kb stats ---------------------------------------------------------------------------------

void add_stats(Commands& commands, CLI::App* kb_cmd) {
  auto args = std::make_shared<KbArgs>();
  CLI::App* cmd =
      commands.add(kb_cmd, "stats",
                   "Triples asserted and inferred, classes, properties, individuals, load time");
  if (cmd == nullptr) return;
  add_kb_options(cmd, *args);
  cmd->callback([=] {
    const auto kb = load(*args, false);
    const auto s = kb.stats();
    if (args->json) {
      nlohmann::json doc{{"files", s.files},
                         {"asserted_triples", s.asserted_triples},
                         {"inferred_triples", s.inferred_triples},
                         {"terms", s.terms},
                         {"classes", s.classes},
                         {"properties", s.properties},
                         {"individuals", s.individuals},
                         {"load_ms", s.load_ms},
                         {"entailment_ms", s.entailment_ms},
                         {"image_cache", s.image_cache},
                         {"version", kb.version()}};
      std::cout << doc.dump(2) << '\n';
      return;
    }
    std::cout << fmt::format(
        "files              {}\nasserted triples   {}\ninferred triples   {}\nterms              "
        "{}\nclasses            {}\nproperties         {}\nindividuals        {}\nload time        "
        "  "
        "{:.3f} ms (entailment {:.3f} ms)\nimage cache        {}\nupdates replayed   {}\n",
        s.files, s.asserted_triples, s.inferred_triples, s.terms, s.classes, s.properties,
        s.individuals, s.load_ms, s.entailment_ms, s.image_cache.empty() ? "off" : s.image_cache,
        kb.version());
  });
}

// ---- bench kb ---------------------------------------------------------------------------------

std::size_t heap_bytes() {
  const struct mallinfo2 m = mallinfo2();
  return m.uordblks + m.hblkhd;
}

// CPU time (user + system, ms) of `serdi -i turtle -o ntriples FILE > /dev/null`; nullopt when
// serdi is not installed (Debian package serdi).
std::optional<double> serdi_cpu_ms(const fs::path& file) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  std::string path = file.string();
  char a0[] = "serdi", a1[] = "-i", a2[] = "turtle", a3[] = "-o", a4[] = "ntriples";
  char* argv[] = {a0, a1, a2, a3, a4, path.data(), nullptr};
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, "serdi", &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return std::nullopt;
  int status = 0;
  struct rusage usage {};
  if (wait4(pid, &status, 0, &usage) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    return std::nullopt;
  auto ms = [](const timeval& t) {
    return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_usec) / 1e3;
  };
  return ms(usage.ru_utime) + ms(usage.ru_stime);
}

struct ScaleRow {
  std::size_t target = 0, asserted = 0, inferred = 0, bytes = 0;
  double cpu_ms = 0, wall_ms = 0, teardown_ms = 0;
  std::optional<double> serdi_ms;
};

// Loads the store-shaped file of about `target` triples as `airet kb` does (from the file:
// parse, index, entailment) and serdi parses the same bytes.
ScaleRow measure_scale(std::size_t target, const std::string& tbox, const fs::path& dir) {
  ScaleRow row;
  row.target = target;
  const fs::path file = dir / fmt::format("store-{}.ttl", target);
  {
    const std::string text = tbox.empty() ? testkit::synthetic_triples_turtle(target)
                                          : testkit::synthetic_airlab_store_turtle(target, tbox);
    std::ofstream(file, std::ios::binary) << text;
  }
  const std::size_t heap0 = heap_bytes();
  testkit::Timer timer;
  auto kb = std::make_unique<kn::KnowledgeBase>(kn::KnowledgeBase::load({file}));
  row.cpu_ms = timer.process_cpu_ms();
  row.wall_ms = timer.wall_ms();
  row.bytes = heap_bytes() - heap0;
  row.asserted = kb->stats().asserted_triples;
  row.inferred = kb->stats().inferred_triples;
  timer.restart();
  kb.reset();
  row.teardown_ms = timer.wall_ms();
  row.serdi_ms = serdi_cpu_ms(file);
  fs::remove(file);
  return row;
}

void add_bench(Commands& commands) {
  auto paths = std::make_shared<std::vector<std::string>>();
  auto json = std::make_shared<bool>(false);
  auto triples = std::make_shared<std::size_t>(100000);
  auto sizes = std::make_shared<std::vector<std::size_t>>(
      std::vector<std::size_t>{10000, 100000, 1000000, 2000000});
  auto tbox_path = std::make_shared<std::string>("ontology/airet.ttl");
  CLI::App* cmd = commands.add(
      commands.bench(), "kb",
      "Knowledge base: load the AIR-lab store, snapshots, load store-shaped files of growing size "
      "beside serdi, typed point lookups");
  if (cmd == nullptr) return;
  cmd->add_option("--kb", *paths,
                  "Store to load (default: ontology/ and worlds/airlab/ under the current folder)");
  cmd->add_option("--triples", *triples, "Size of the generated store for the lookups");
  cmd->add_option("--sizes", *sizes, "Sizes (triples) of the store-shaped files to load")
      ->delimiter(',');
  cmd->add_option("--tbox", *tbox_path,
                  "TBox heading the store-shaped files (empty: a generated class tree)");
  cmd->add_flag("--json", *json, "Print one JSON document on stdout");
  cmd->callback([=] {
    std::vector<Latency> results;
    std::vector<fs::path> store;
    for (const auto& p : *paths) store.emplace_back(p);
    if (store.empty())
      for (const char* p :
           {"ontology/airet.ttl", "ontology/airet-constraints.ttl", "worlds/airlab"})
        if (fs::exists(p)) store.emplace_back(p);
    if (!store.empty()) {
      results.push_back(measure(
          "kb: load AIR-lab store (parse + entailment)",
          [&] { (void)kn::KnowledgeBase::load(store); }, 200, 5));
      {
        // The same load through an image cache of its own (the first load writes the image).
        std::string cache = (fs::temp_directory_path() / "airet-bench-kb-cache-XXXXXX").string();
        if (::mkdtemp(cache.data()) == nullptr) throw airet::Error("cannot make " + cache, "io");
        kn::LoadOptions cached;
        cached.image_cache = cache;
        (void)kn::KnowledgeBase::load(store, cached);
        if (kn::KnowledgeBase::load(store, cached).stats().image_cache.rfind("loaded", 0) == 0)
          results.push_back(measure(
              "kb: load AIR-lab store from its image (cache hit)",
              [&] { (void)kn::KnowledgeBase::load(store, cached); }, 500, 20));
        std::error_code ec;
        fs::remove_all(cache, ec);
      }
      const auto loaded = kn::KnowledgeBase::load(store);
      const kn::Snapshot snap = loaded.snapshot();
      results.push_back(measure(
          "kb: AIR-lab snapshot()", [&] { (void)loaded.snapshot(); }, 500, 20));
      results.push_back(measure(
          "kb: AIR-lab from_snapshot() (a trial's copy)",
          [&] { (void)kn::KnowledgeBase::from_snapshot(snap); }, 2000, 50));
      auto trial = kn::KnowledgeBase::from_snapshot(snap);
      const kn::TermId servo = trial.resolve("ServomotorLeftTiago1");
      const kn::TermId health = trial.resolve("airet:hasHealth");
      const kn::TermId failed = trial.resolve("airet:Failed");
      if (servo && health && failed)
        results.push_back(measure(
            "kb: AIR-lab set() a health + restore()",
            [&] {
              trial.set(servo, health, kn::Value::resource(failed));
              trial.restore(snap);
            },
            500, 20));
      results.push_back(measure(
          "kb: AIR-lab restore()", [&] { trial.restore(snap); }, 2000, 50));
    }

    // Scale: store-shaped files of growing size, end to end, beside serdi on the same bytes.
    std::string tbox;
    if (!tbox_path->empty()) {
      std::ifstream in(*tbox_path, std::ios::binary);
      if (in) tbox.assign(std::istreambuf_iterator<char>(in), {});
    }
    const fs::path dir = fs::temp_directory_path() / fmt::format("airet-bench-kb-{}", ::getpid());
    fs::create_directories(dir);
    std::vector<ScaleRow> rows;
    for (std::size_t n : *sizes) rows.push_back(measure_scale(n, tbox, dir));
    fs::remove_all(dir);

    const std::string text = testkit::synthetic_triples_turtle(*triples);
    kn::KnowledgeBase big;
    results.push_back(measure(
        fmt::format("kb: load generated {}-triple store", *triples),
        [&] {
          kn::KnowledgeBase kb;
          kb.load_text(text, kn::Syntax::Turtle, "generated.ttl");
          big = std::move(kb);
        },
        5, 1));
    const kn::TermId width = big.require("airet:width");
    const kn::TermId part = big.require("airet:hasPart");
    // The generator writes individuals lab:I0 .. lab:I(n-1), n depending on the size (the TBox
    // comes first, so a small store has few): n by bisection, then subjects spread over them.
    auto individual = [&](std::size_t i) { return big.resolve("lab:I" + std::to_string(i)); };
    std::size_t individuals = 0;
    if (individual(0) != kn::kNoTerm) {
      std::size_t lo = 1, hi = 2;  // individual(lo - 1) exists
      while (individual(hi - 1) != kn::kNoTerm) hi *= 2;
      while (lo < hi) {  // the first missing index lies in [lo, hi)
        const std::size_t mid = lo + (hi - lo) / 2;
        if (individual(mid) != kn::kNoTerm)
          lo = mid + 1;
        else
          hi = mid;
      }
      individuals = lo;
    }
    if (individuals == 0)
      throw std::runtime_error(fmt::format(
          "bench kb: the generated {}-triple store holds no individual (use --triples of at least "
          "2000)",
          *triples));
    std::vector<kn::TermId> subjects;
    for (std::size_t i = 0; i < 1024; ++i) subjects.push_back(individual((i * 7) % individuals));
    std::size_t at = 0;
    double sink = 0;
    results.push_back(measure(
        "kb: typed point lookup number(s, airet:width)",
        [&] { sink += *big.number(subjects[at++ & 1023], width); }, 2000, 100, 1000));
    results.push_back(measure(
        "kb: objects(s, airet:hasPart) (entailed)",
        [&] { sink += static_cast<double>(big.objects(subjects[at++ & 1023], part).size()); }, 2000,
        100, 1000));
    results.push_back(measure(
        "kb: resolve local name",
        [&, local = "I" + std::to_string(individuals / 2)] { sink += big.resolve(local); }, 2000,
        100, 100));
    kn::TermId s = subjects[0];
    double w = 0.5;
    results.push_back(measure(
        "kb: set a number (incremental entailment, no journal)",
        [&] {
          w = w > 0.9 ? 0.1 : w + 0.01;
          big.set(s, width, kn::Value::number(w));
        },
        500, 10));
    if (sink == 42.4242) std::cerr << "";

    auto per = [](double ms, std::size_t n) { return n ? ms * 1e3 / static_cast<double>(n) : 0.0; };
    if (*json) {
      nlohmann::json doc;
      doc["machine"] = machine_description();
      doc["results"] = nlohmann::json::array();
      for (const auto& r : results) doc["results"].push_back(to_json(r));
      doc["scale"] = nlohmann::json::array();
      for (const auto& r : rows)
        doc["scale"].push_back(
            {{"asserted_triples", r.asserted},
             {"inferred_triples", r.inferred},
             {"cpu_ms", r.cpu_ms},
             {"wall_ms", r.wall_ms},
             {"cpu_us_per_triple", per(r.cpu_ms, r.asserted)},
             {"triples_per_s", r.cpu_ms > 0 ? static_cast<double>(r.asserted) / r.cpu_ms * 1e3 : 0},
             {"bytes_per_triple", r.asserted ? static_cast<double>(r.bytes) / r.asserted : 0},
             {"teardown_ms", r.teardown_ms},
             {"serdi_cpu_ms", r.serdi_ms ? nlohmann::json(*r.serdi_ms) : nlohmann::json()},
             {"serdi_ratio", r.serdi_ms && *r.serdi_ms > 0 ? nlohmann::json(r.cpu_ms / *r.serdi_ms)
                                                           : nlohmann::json()}});
      std::cout << doc.dump(2) << "\n";
      return;
    }
    print_latencies(results, false);
    std::cout << "\nstore-shaped files, end to end (read + parse + index + entailment), CPU time:\n"
              << fmt::format("{:>10} {:>10} {:>10} {:>9} {:>11} {:>8} {:>10} {:>9} {:>7}\n",
                             "asserted", "inferred", "cpu ms", "us/triple", "triples/s", "B/triple",
                             "teardown", "serdi ms", "ratio");
    for (const auto& r : rows)
      std::cout << fmt::format(
          "{:>10} {:>10} {:>10.1f} {:>9.3f} {:>11.0f} {:>8.0f} {:>8.1f}ms {:>9} {:>7}\n",
          r.asserted, r.inferred, r.cpu_ms, per(r.cpu_ms, r.asserted),
          r.cpu_ms > 0 ? static_cast<double>(r.asserted) / r.cpu_ms * 1e3 : 0.0,
          r.asserted ? static_cast<double>(r.bytes) / static_cast<double>(r.asserted) : 0.0,
          r.teardown_ms, r.serdi_ms ? fmt::format("{:.1f}", *r.serdi_ms) : "n/a",
          r.serdi_ms && *r.serdi_ms > 0 ? fmt::format("{:.2f}x", r.cpu_ms / *r.serdi_ms) : "n/a");
  });
}

}  // namespace

void add_knowledge_commands(Commands& commands) {
  CLI::App* kb = commands.add("kb", "Knowledge base: check, show, set, stats");
  if (kb != nullptr) kb->require_subcommand(1);
  add_check(commands, kb);
  add_show(commands, kb);
  add_set(commands, kb);
  add_stats(commands, kb);
  add_bench(commands);
}

}  // namespace airet::app
