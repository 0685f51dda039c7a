// Lexical forms of the XSD datatypes we read. Neither serd nor raptor checks them
// ("1.2.3"^^xsd:double parses), so we do.
#include <locale.h>

#include <array>
#include <cerrno>
#include <clocale>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "airet/knowledge/vocabulary.hpp"
#include "impl.hpp"

namespace airet::knowledge::detail {

namespace {

std::string_view xsd_local(std::string_view datatype_iri) {
  if (datatype_iri.substr(0, vocab::xsd.size()) != vocab::xsd) return {};
  return datatype_iri.substr(vocab::xsd.size());
}

bool is_digits(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s)
    if (c < '0' || c > '9') return false;
  return true;
}

// [+-]? digits
bool valid_integer(std::string_view s) {
  if (!s.empty() && (s[0] == '+' || s[0] == '-')) s.remove_prefix(1);
  return is_digits(s);
}

// [+-]? (digits ('.' digits?)? | '.' digits)
bool valid_decimal(std::string_view s) {
  if (!s.empty() && (s[0] == '+' || s[0] == '-')) s.remove_prefix(1);
  const auto dot = s.find('.');
  if (dot == std::string_view::npos) return is_digits(s);
  const auto whole = s.substr(0, dot);
  const auto frac = s.substr(dot + 1);
  if (whole.empty() && frac.empty()) return false;
  return (whole.empty() || is_digits(whole)) && (frac.empty() || is_digits(frac));
}

// decimal ([eE] integer)? | INF | -INF | +INF | NaN
bool valid_double(std::string_view s) {
  if (s == "INF" || s == "-INF" || s == "+INF" || s == "NaN") return true;
  const auto e = s.find_first_of("eE");
  if (e == std::string_view::npos) return valid_decimal(s);
  return valid_decimal(s.substr(0, e)) && valid_integer(s.substr(e + 1));
}

// strtod in the C locale, not the process's: a library in a program that called setlocale must
// not read "0.5" as 0 in a comma locale. (from_chars differs from strtod at the edges of range.)
double parse_double(std::string_view s) {
  if (s == "INF" || s == "+INF") return HUGE_VAL;
  if (s == "-INF") return -HUGE_VAL;
  if (s == "NaN") return std::nan("");
  static const locale_t c_locale = ::newlocale(LC_ALL_MASK, "C", nullptr);
  const std::string copy(s);
  return ::strtod_l(copy.c_str(), nullptr, c_locale);
}

}  // namespace

LexicalKind lexical_kind(std::string_view datatype_iri) {
  const auto local = xsd_local(datatype_iri);
  if (local.empty()) return LexicalKind::Unchecked;
  if (local == "double" || local == "float" || local == "decimal") return LexicalKind::Number;
  if (local == "integer" || local == "int" || local == "long" || local == "short" ||
      local == "byte" || local == "nonNegativeInteger" || local == "positiveInteger" ||
      local == "nonPositiveInteger" || local == "negativeInteger" || local == "unsignedInt" ||
      local == "unsignedLong" || local == "unsignedShort" || local == "unsignedByte")
    return LexicalKind::Integer;
  if (local == "boolean") return LexicalKind::Boolean;
  if (local == "string" || local == "normalizedString" || local == "token")
    return LexicalKind::String;
  return LexicalKind::Unchecked;
}

bool is_numeric_datatype(std::string_view datatype_iri) {
  const auto kind = lexical_kind(datatype_iri);
  return kind == LexicalKind::Number || kind == LexicalKind::Integer;
}

std::string check_lexical(std::string_view lexical, std::string_view datatype_iri, double* number,
                          bool* has_number) {
  *has_number = false;
  const auto local = xsd_local(datatype_iri);
  switch (lexical_kind(datatype_iri)) {
    case LexicalKind::Number: {
      const bool ok = local == "decimal" ? valid_decimal(lexical) : valid_double(lexical);
      if (!ok) return "\"" + std::string(lexical) + "\" is not a valid xsd:" + std::string(local);
      *number = parse_double(lexical);
      *has_number = true;
      return {};
    }
    case LexicalKind::Integer: {
      if (!valid_integer(lexical))
        return "\"" + std::string(lexical) + "\" is not a valid xsd:" + std::string(local);
      const bool negative = lexical[0] == '-';
      const bool zero = lexical.find_first_not_of("+-0") == std::string_view::npos;
      if ((local == "positiveInteger" && (negative || zero)) ||
          (local == "negativeInteger" && (!negative || zero)) ||
          ((local == "nonNegativeInteger" || local.substr(0, 8) == "unsigned") && negative &&
           !zero) ||
          (local == "nonPositiveInteger" && !negative && !zero))
        return "\"" + std::string(lexical) + "\" is out of range for xsd:" + std::string(local);
      *number = parse_double(lexical);
      *has_number = true;
      return {};
    }
    case LexicalKind::Boolean:
      if (lexical != "true" && lexical != "false" && lexical != "1" && lexical != "0")
        return "\"" + std::string(lexical) + "\" is not a valid xsd:boolean";
      return {};
    case LexicalKind::String:
    case LexicalKind::Unchecked:
      return {};
  }
  return {};
}

std::uint32_t crc32(std::string_view data) {
  static const auto table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320U ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  std::uint32_t crc = 0xFFFFFFFFU;
  for (unsigned char ch : data) crc = table[(crc ^ ch) & 0xFF] ^ (crc >> 8);
  return crc ^ 0xFFFFFFFFU;
}

std::string escape_ntriples(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '\\':
        out += "\\\\";
        break;
      case '"':
        out += "\\\"";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string ntriples_term(const Impl& impl, TermId id) {
  const Term& t = impl.term(id);
  switch (t.kind) {
    case TermKind::Iri: {
      // Characters N-Triples does not allow inside <>, as \uXXXX (the journal reads them back).
      std::string out = "<";
      for (unsigned char c : t.text) {
        if (c < 0x20 || c == '>' || c == '<' || c == '"' || c == '\\' || c == ' ') {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04X", c);
          out += buf;
        } else {
          out += static_cast<char>(c);
        }
      }
      return out + ">";
    }
    case TermKind::Blank:
      return "_:" + t.text;
    case TermKind::Literal: {
      std::string out = "\"" + escape_ntriples(t.text) + "\"";
      if (!t.language.empty()) return out + "@" + t.language;
      if (t.datatype != kNoTerm && t.datatype != impl.wk.xsd_string)
        out += "^^<" + impl.term(t.datatype).text + ">";
      return out;
    }
  }
  return {};
}

}  // namespace airet::knowledge::detail
