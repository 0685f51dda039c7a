#pragma once
// Checks on the bytes of a file before (or beside) serd and raptor, where a defect or a laxness of
// the parser forces them (docs/knowledge.md, "What is accepted and refused"). Each is one linear
// pass; none is an RDF parser: serd and raptor still read every triple.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace airet::knowledge::detail {

struct PrescanProblem {
  unsigned line = 1;
  std::string message;
};

// XML: element nesting deeper than max_depth, NUL bytes, and the DOCTYPE: external general or
// parameter entities, parameter-entity declarations and references, character references that
// smuggle markup into an entity value, and internal entity expansion beyond
// max_expansion_bytes (billion laughs, quadratic blow-up). Also every xml:lang value (raptor2
// 2.0.15 keeps the tag length in 8 bits and corrupts its heap at 256 characters) and an rdf:
// prefix bound to a namespace other than RDF's.
std::optional<PrescanProblem> prescan_xml(std::string_view text, std::size_t max_depth,
                                          std::size_t max_expansion_bytes);

// Turtle: nesting of [ ] and ( ) deeper than max_depth (serd crashes on ~10^6 levels), NUL bytes.
// Collects the offsets of bare quotes inside long strings that are followed by a backslash
// (`"""a"\\b"""`): serd 0.30.16 misreads the escape after them, so the loader writes them as
// `\"` (same string) before serd reads the text.
std::optional<PrescanProblem> prescan_turtle(std::string_view text, std::size_t max_depth,
                                             std::vector<std::size_t>* quotes_to_escape);

// Strict RDF 1.1 N-Triples, which serd's reader does not enforce: one triple per line, only
// <IRI>, _:label and "literal" terms (no `a`, no prefixed names, no directives), ending in '.'.
std::optional<PrescanProblem> prescan_ntriples(std::string_view text);

// OWL syntaxes we have no parser for, recognised by their first tokens: a message, else empty.
std::string unsupported_syntax(std::string_view text);

// Empty when `bytes` is well-formed UTF-8 (no overlong forms, no surrogates, nothing past
// U+10FFFF), else what is wrong.
std::string utf8_problem(std::string_view bytes);

// Empty when `tag` is a BCP 47 language tag of the well-formed shape
// [A-Za-z]{1,8}(-[A-Za-z0-9]{1,8})* and at most kMaxLanguageTag characters, else what is wrong.
inline constexpr std::size_t kMaxLanguageTag = 64;
std::string language_tag_problem(std::string_view tag);

}  // namespace airet::knowledge::detail
