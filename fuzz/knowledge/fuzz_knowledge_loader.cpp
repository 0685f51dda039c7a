// libFuzzer target: the Turtle / N-Triples / RDF/XML loader, entailment and validation on
// arbitrary bytes. The first byte picks the syntax. Errors must be KnowledgeErrors, never crashes.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "airet/knowledge/knowledge.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace kn = airet::knowledge;
  if (size == 0) return 0;
  const kn::Syntax syntax = data[0] % 3 == 0   ? kn::Syntax::Turtle
                            : data[0] % 3 == 1 ? kn::Syntax::NTriples
                                               : kn::Syntax::RdfXml;
  const std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);
  kn::KnowledgeBase kb;
  kn::LoadOptions options;
  options.throw_on_error = false;
  try {
    kb.load_text(text, syntax, "fuzz", options);
    (void)kb.validate();
    (void)kb.stats();
  } catch (const kn::KnowledgeError&) {
  }
  return 0;
}
