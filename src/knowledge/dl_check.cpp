// Konclude as a subprocess. Its traps (dependencies.md §2): it hangs with one worker, so always
// -w 2 or more; it exits 0 and says "consistent" for a missing or unparsable file, so we write the
// input ourselves (the asserted graph as N-Triples, which is Turtle), check that it exists, and
// read the verdict from its log; it can take long, so it runs under a timeout and is killed.
#include "airet/knowledge/dl_check.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <fstream>
#include <set>
#include <thread>

#include <tinyxml2.h>

#include "airet/knowledge/vocabulary.hpp"

namespace airet::knowledge {

namespace fs = std::filesystem;

namespace {

struct RunResult {
  bool started = false;
  bool timed_out = false;
  int status = -1;
  int signal = 0;  // the signal that ended it, if one did (a crash)
  std::string log;
};

RunResult run(const std::vector<std::string>& argv, const fs::path& log_path,
              std::chrono::milliseconds timeout) {
  RunResult result;
  const pid_t pid = ::fork();
  if (pid < 0) return result;
  if (pid == 0) {
    const int fd = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      ::dup2(fd, 1);
      ::dup2(fd, 2);
      ::close(fd);
    }
    const int null_in = ::open("/dev/null", O_RDONLY);
    if (null_in >= 0) ::dup2(null_in, 0);
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    ::execv(args[0], args.data());
    ::_exit(127);
  }
  result.started = true;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  int status = 0;
  for (;;) {
    const pid_t done = ::waitpid(pid, &status, WNOHANG);
    if (done == pid) break;
    if (std::chrono::steady_clock::now() >= deadline) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      result.timed_out = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (!result.timed_out && WIFSIGNALED(status)) result.signal = WTERMSIG(status);
  std::ifstream in(log_path);
  result.log.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return result;
}

std::string term_nt(const KnowledgeBase& kb, TermId id) {
  const Term& t = kb.term(id);
  auto escape = [](const std::string& s) {
    std::string out;
    for (char c : s) {
      if (c == '\\' || c == '"')
        out += '\\', out += c;
      else if (c == '\n')
        out += "\\n";
      else if (c == '\r')
        out += "\\r";
      else
        out += c;
    }
    return out;
  };
  switch (t.kind) {
    case TermKind::Iri:
      return "<" + t.text + ">";
    case TermKind::Blank:
      return "_:" + t.text;
    case TermKind::Literal: {
      std::string out = "\"" + escape(t.text) + "\"";
      if (!t.language.empty()) return out + "@" + t.language;
      if (t.datatype != kNoTerm) out += "^^<" + kb.term(t.datatype).text + ">";
      return out;
    }
  }
  return {};
}

// Location of the first asserted triple about `subject`, for messages about a class.
SourceLocation where_declared(const KnowledgeBase& kb, TermId subject) {
  SourceLocation best;
  for (const auto& f : kb.facts_about(subject)) {
    auto loc = kb.location(f.triple);
    if (loc &&
        (best.file.empty() || std::pair(loc->file, loc->line) < std::pair(best.file, best.line)))
      best = *loc;
  }
  return best;
}

std::string sigabbrev(int signal) {
  switch (signal) {
    case SIGSEGV:
      return "SIGSEGV";
    case SIGABRT:
      return "SIGABRT";
    case SIGKILL:
      return "SIGKILL";
    case SIGBUS:
      return "SIGBUS";
    case SIGFPE:
      return "SIGFPE";
    case SIGILL:
      return "SIGILL";
    case SIGTERM:
      return "SIGTERM";
    default:
      return ::strsignal(signal);
  }
}

std::string log_problem(const std::string& log) {
  for (const char* marker : {"not found", "failed", "Failed", "rror"}) {
    const auto at = log.find(marker);
    if (at == std::string::npos) continue;
    const auto begin = log.rfind('\n', at);
    const auto end = log.find('\n', at);
    return log.substr(begin == std::string::npos ? 0 : begin + 1,
                      end == std::string::npos ? std::string::npos : end - begin - 1);
  }
  return {};
}

}  // namespace

DlCheckResult dl_check(const KnowledgeBase& kb, const DlCheckOptions& options) {
  DlCheckResult result;
  const auto start = std::chrono::steady_clock::now();
  auto note = [&](Severity severity, std::string message, SourceLocation where = {}) {
    result.diagnostics.push_back({severity, where.file, where.line, "dl", std::move(message)});
  };
  if (::access(options.konclude.c_str(), X_OK) != 0) {
    result.no_verdict_reason = "Konclude is not installed";
    note(Severity::Note, "Konclude is not installed (" + options.konclude.string() +
                             "): OWL DL consistency was not checked; Airet's own checks ran");
    return result;
  }
  result.reasoner_available = true;
  const int workers = options.workers < 2 ? 2 : options.workers;  // -w 1 hangs

  char tmpl[] = "/tmp/airet-konclude-XXXXXX";
  if (!::mkdtemp(tmpl)) {
    note(Severity::Error, "cannot create a temporary folder for Konclude");
    return result;
  }
  const fs::path dir = tmpl;
  const fs::path input = dir / "kb.ttl";
  const TermId imports = kb.find_iri(std::string(vocab::owl) + "imports");
  {
    std::ofstream out(input, std::ios::binary);
    std::size_t written = 0;
    kb.for_each_fact([&](const Fact& f) {
      if (f.origin != Origin::Asserted || f.triple.predicate == imports) return;
      out << term_nt(kb, f.triple.subject) << ' ' << term_nt(kb, f.triple.predicate) << ' '
          << term_nt(kb, f.triple.object) << " .\n";
      ++written;
    });
    if (written == 0) {  // Konclude would call it consistent; nothing was checked
      out.close();
      std::error_code ignored;
      fs::remove_all(dir, ignored);
      result.no_verdict_reason = "nothing was loaded";
      note(Severity::Warning, "nothing was loaded: there is nothing for Konclude to check");
      return result;
    }
  }
  std::error_code ec;
  if (!fs::is_regular_file(input, ec) || fs::file_size(input, ec) == 0) {
    note(Severity::Error, "could not write the Konclude input " + input.string());
    fs::remove_all(dir, ec);
    return result;
  }

  const std::string konclude = options.konclude.string();
  const auto consistency =
      run({konclude, "consistency", "-w", std::to_string(workers), "-i", input.string()},
          dir / "consistency.log", options.timeout);
  if (!consistency.started) {
    result.no_verdict_reason = "cannot start " + konclude;
    note(Severity::Error, "cannot start " + konclude);
  } else if (consistency.timed_out) {
    result.no_verdict_reason = "timed out after " + std::to_string(options.timeout.count()) + " ms";
    note(Severity::Warning, "Konclude did not finish the consistency check within " +
                                std::to_string(options.timeout.count()) + " ms (killed)");
  } else if (consistency.signal != 0) {
    result.no_verdict_reason = "Konclude crashed with signal " +
                               std::to_string(consistency.signal) + " (" +
                               sigabbrev(consistency.signal) + ")";
    note(Severity::Error, result.no_verdict_reason + ": no DL verdict");
  } else if (consistency.log.find("is inconsistent.") != std::string::npos) {
    result.ran = true;
    result.consistent = false;
    note(Severity::Error,
         "the knowledge base is inconsistent (Konclude): some individual "
         "cannot satisfy its classes, e.g. members of disjoint classes");
  } else if (consistency.log.find("is consistent.") != std::string::npos &&
             log_problem(consistency.log).empty()) {
    result.ran = true;
  } else {
    const std::string problem = log_problem(consistency.log);
    result.no_verdict_reason =
        "Konclude gave no verdict" + (problem.empty() ? std::string() : ": " + problem);
    note(Severity::Error, result.no_verdict_reason);
  }

  if (result.ran && result.consistent && options.unsatisfiable_classes) {
    const fs::path owx = dir / "classes.owx";
    const auto classification = run({konclude, "classification", "-w", std::to_string(workers),
                                     "-i", input.string(), "-o", owx.string()},
                                    dir / "classification.log", options.timeout);
    tinyxml2::XMLDocument doc;
    if (classification.log.find("is inconsistent") != std::string::npos) {
      // Seen with Konclude 0.7: `consistency` said consistent where `classification` (right)
      // found the ABox inconsistent (a decimal value for an xsd:double property).
      result.consistent = false;
      note(Severity::Error,
           "the knowledge base is inconsistent (Konclude classification): e.g. "
           "a value outside its property's datatype, or members of disjoint "
           "classes");
    } else if (classification.timed_out) {
      note(Severity::Warning, "Konclude did not finish classification within " +
                                  std::to_string(options.timeout.count()) + " ms (killed)");
    } else if (doc.LoadFile(owx.c_str()) != tinyxml2::XML_SUCCESS || !doc.RootElement()) {
      note(Severity::Warning,
           "Konclude wrote no class hierarchy; unsatisfiable classes were "
           "not checked");
    } else {
      const std::string nothing = std::string(vocab::owl) + "Nothing";
      const std::string thing = std::string(vocab::owl) + "Thing";
      std::set<std::string> unsat;
      for (auto* eq = doc.RootElement()->FirstChildElement("EquivalentClasses"); eq;
           eq = eq->NextSiblingElement("EquivalentClasses")) {
        std::vector<std::string> members;
        bool has_nothing = false;
        for (auto* c = eq->FirstChildElement("Class"); c; c = c->NextSiblingElement("Class")) {
          const char* iri = c->Attribute("IRI");
          const char* abbreviated = c->Attribute("abbreviatedIRI");
          std::string name = iri ? iri : "";
          if (!iri && abbreviated && std::string_view(abbreviated) == "owl:Nothing") name = nothing;
          if (name == nothing)
            has_nothing = true;
          else if (!name.empty() && name != thing)
            members.push_back(name);
        }
        if (has_nothing) unsat.insert(members.begin(), members.end());
      }
      for (const auto& iri : unsat) {
        result.unsatisfiable_classes.push_back(iri);
        const TermId id = kb.find_iri(iri);
        note(Severity::Error,
             "class " + (id ? kb.display(id) : "<" + iri + ">") +
                 " is unsatisfiable (Konclude): no individual can belong to it",
             id ? where_declared(kb, id) : SourceLocation{});
      }
    }
  }
  fs::remove_all(dir, ec);
  result.elapsed_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace airet::knowledge
