#include "value_parsing.hpp"

#include <charconv>
#include <cmath>
#include <optional>

#include "airet/knowledge/knowledge.hpp"

namespace airet::ros {

namespace {

namespace kn = knowledge;

std::optional<double> finite_number(const std::string& text) {
  double v = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (ec != std::errc() || ptr != end || !std::isfinite(v)) return std::nullopt;
  return v;
}

}  // namespace

kn::Value parse_value(const kn::KnowledgeBase& kb, kn::TermId property, const std::string& text) {
  const std::string owl(kn::vocab::owl), xsd(kn::vocab::xsd);
  const kn::TermId type = kb.find_iri(std::string(kn::vocab::rdf) + "type");
  const kn::TermId range = kb.find_iri(std::string(kn::vocab::rdfs) + "range");
  const bool is_object =
      property == type || kb.is_instance_of(property, kb.find_iri(owl + "ObjectProperty"));
  if (is_object) return kn::Value::resource(kb.require(text));
  for (kn::TermId r : kb.objects(property, range)) {
    const std::string& iri = kb.term(r).text;
    if (iri.rfind(xsd, 0) != 0) continue;
    const std::string local = iri.substr(xsd.size());
    if (local == "string") return kn::Value::text(text);
    if (local == "double" || local == "float" || local == "decimal") {
      const auto v = finite_number(text);
      if (!v)
        throw kn::KnowledgeError("value '" + text + "' for " + kb.display(property) +
                                 " is not a finite number (its range is " + kb.display(r) + ")");
      return local == "double" ? kn::Value::number(*v) : kn::Value::literal(text, iri);
    }
    return kn::Value::literal(text, iri);
  }
  if (!kb.is_instance_of(property, kb.find_iri(owl + "DatatypeProperty")))
    if (const kn::TermId known = kb.resolve(text);
        known != kn::kNoTerm && kb.term(known).kind != kn::TermKind::Literal)
      return kn::Value::resource(known);
  if (const auto v = finite_number(text)) return kn::Value::number(*v);
  if (text == "true" || text == "false") return kn::Value::boolean(text == "true");
  return kn::Value::text(text);
}

}  // namespace airet::ros
