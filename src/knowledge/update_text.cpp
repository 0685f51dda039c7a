// Updates written as text (`airet kb set`, airetd): journals beside the --kb paths, values typed
// by their property, and the refusal of an update that `airet kb check` would reject.
#include "airet/knowledge/update_text.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <set>

#include "airet/knowledge/vocabulary.hpp"

namespace airet::knowledge {

namespace {

namespace fs = std::filesystem;
namespace kn = airet::knowledge;

bool same_file(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  return fs::weakly_canonical(a, ec) == fs::weakly_canonical(b, ec);
}

fs::path weakly_canonical_or_same(const fs::path& p) {
  std::error_code ec;
  auto c = fs::weakly_canonical(p, ec);
  return ec ? p : c;
}

// A decimal number as XSD writes it ([+-]digits[.digits][e[+-]digits]); never NaN, an infinity
// or a hex float (which strtod also reads). nullopt when `text` is not written as a number.
std::optional<double> finite_number(const std::string& text, const kn::KnowledgeBase& kb,
                                    kn::TermId property) {
  std::size_t i = 0;
  auto digits = [&] {
    const std::size_t from = i;
    while (i < text.size() && text[i] >= '0' && text[i] <= '9') ++i;
    return i - from;
  };
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
  std::size_t mantissa = digits();
  if (i < text.size() && text[i] == '.') {
    ++i;
    mantissa += digits();
  }
  bool ok = mantissa > 0;
  if (ok && i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
    ok = digits() > 0;
  }
  std::string lower = text;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (!lower.empty() && (lower[0] == '+' || lower[0] == '-')) lower.erase(0, 1);
  if (lower == "nan" || lower == "inf" || lower == "infinity")
    throw kn::KnowledgeError("value '" + text + "' for " + kb.display(property) +
                             " is not a finite number (NaN and infinities are never quantities)");
  if (!ok || i != text.size()) return std::nullopt;
  const double v = std::strtod(text.c_str(), nullptr);
  if (!std::isfinite(v))
    throw kn::KnowledgeError("value '" + text + "' for " + kb.display(property) +
                             " is out of the range of a double");
  return v;
}

}  // namespace

kn::Value parse_value(const kn::KnowledgeBase& kb, kn::TermId property, const std::string& text) {
  const std::string owl(kn::vocab::owl), xsd(kn::vocab::xsd);
  const kn::TermId type = kb.find_iri(std::string(kn::vocab::rdf) + "type");
  const kn::TermId range_p = kb.find_iri(std::string(kn::vocab::rdfs) + "range");
  const kn::TermId object_property = kb.find_iri(owl + "ObjectProperty");
  const kn::TermId datatype_property = kb.find_iri(owl + "DatatypeProperty");
  const bool is_object = kb.is_instance_of(property, object_property) || property == type;
  if (is_object) return kn::Value::resource(kb.require(text));
  for (kn::TermId r : kb.objects(property, range_p)) {
    const std::string& range = kb.term(r).text;
    if (range.rfind(xsd, 0) != 0) continue;
    const std::string local = range.substr(xsd.size());
    if (local == "string") return kn::Value::text(text);
    if (local == "double" || local == "float" || local == "decimal") {
      const auto v = finite_number(text, kb, property);
      if (!v)
        throw kn::KnowledgeError("value '" + text + "' for " + kb.display(property) +
                                 " is not a number (its range is " + kb.display(r) + ")");
      if (local == "double") return kn::Value::number(*v);
      return kn::Value::literal(text, range);
    }
    return kn::Value::literal(text, range);
  }
  if (!kb.is_instance_of(property, datatype_property))
    if (const kn::TermId known = kb.resolve(text);
        known != kn::kNoTerm && kb.term(known).kind != kn::TermKind::Literal)
      return kn::Value::resource(known);
  if (const auto v = finite_number(text, kb, property)) return kn::Value::number(*v);
  if (text == "true" || text == "false") return kn::Value::boolean(text == "true");
  return kn::Value::text(text);
}

// The errors of `after` that `before` does not have (same check and message).
std::vector<kn::Diagnostic> new_errors(const std::vector<kn::Diagnostic>& before,
                                       const std::vector<kn::Diagnostic>& after) {
  std::set<std::pair<std::string, std::string>> known;
  for (const auto& d : before)
    if (d.severity == kn::Severity::Error) known.emplace(d.check, d.message);
  std::vector<kn::Diagnostic> out;
  for (const auto& d : after)
    if (d.severity == kn::Severity::Error && !known.count({d.check, d.message})) out.push_back(d);
  return out;
}

fs::path journal_beside(const fs::path& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) return path / "airet-updates.journal";
  return fs::path(path.string() + ".journal");
}

bool is_in_vocabulary(const fs::path& path, const fs::path& vocabulary) {
  if (vocabulary.empty()) return false;
  const auto v = weakly_canonical_or_same(vocabulary);
  const auto p = weakly_canonical_or_same(path);
  return p == v || p.parent_path() == v;
}

std::vector<fs::path> default_journals(const std::vector<fs::path>& paths,
                                       const fs::path& vocabulary, bool warn) {
  std::vector<fs::path> out;
  for (const auto& p : paths) {
    const auto j = journal_beside(p);
    if (is_in_vocabulary(p, vocabulary)) {
      std::error_code ec;
      if (warn && fs::exists(j, ec))
        std::cerr << "airet: warning: ignored " << j.string()
                  << ": the shipped vocabulary never holds a journal (move it beside the store it "
                     "changes, or delete it)\n";
      continue;
    }
    out.push_back(weakly_canonical_or_same(j));
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

KnowledgeBase load_with_journals(const std::vector<fs::path>& paths,
                                 const std::vector<fs::path>& catalogs, const fs::path& journal,
                                 bool collect_errors, const std::optional<fs::path>& skip,
                                 bool announce, const fs::path& vocabulary,
                                 const fs::path& image_cache) {
  kn::LoadOptions options;
  options.image_cache = image_cache;
  for (const auto& c : catalogs) options.catalogs.emplace_back(c);
  options.throw_on_error = !collect_errors;
  auto kb = kn::KnowledgeBase::load(paths, options);
  const auto journals = journal.empty() ? default_journals(paths, vocabulary, announce)
                                        : std::vector<fs::path>{journal};
  for (const auto& j : journals) {
    if (skip && same_file(j, *skip)) continue;
    const std::size_t records = kb.replay_journal(j);
    if (records > 0 && announce)
      std::cerr << "airet: replayed " << records << " update(s) from " << j.string()
                << " (delete it to return to the files as written)\n";
  }
  return kb;
}

}  // namespace airet::knowledge
