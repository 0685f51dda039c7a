// Byte-level checks forced by parser defects and laxness (see prescan.hpp). Each function is a
// single forward pass; on malformed input they stay lenient and leave the error to the parser.
#include "prescan.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "airet/knowledge/vocabulary.hpp"

namespace airet::knowledge::detail {

namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n';
}
bool is_alpha(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
}
bool is_digit(char c) {
  return c >= '0' && c <= '9';
}

unsigned count_lines(std::string_view s, std::size_t from, std::size_t to) {
  return static_cast<unsigned>(std::count(s.begin() + static_cast<std::ptrdiff_t>(from),
                                          s.begin() + static_cast<std::ptrdiff_t>(to), '\n'));
}

// ---- XML ------------------------------------------------------------------------------------

struct Entity {
  std::string_view value;  // replacement text as written (character references not expanded)
  std::size_t expanded = 0;
  enum State : std::uint8_t { New, Computing, Done } state = New;
};

class XmlScan {
 public:
  XmlScan(std::string_view s, std::size_t max_depth, std::size_t max_expansion)
      : s_(s), max_depth_(max_depth), max_expansion_(max_expansion) {}

  std::optional<PrescanProblem> run() {
    for (i_ = 0; i_ < s_.size() && !problem_; ++i_) {
      const char c = s_[i_];
      if (c == '\n') {
        ++line_;
      } else if (c == '\0') {
        fail(line_, "NUL byte in the file");
      } else if (c == '&') {
        reference(i_);
      } else if (c == '<' && i_ + 1 < s_.size()) {
        markup();
      }
    }
    return problem_;
  }

 private:
  void fail(unsigned at, std::string message) {
    if (!problem_) problem_ = PrescanProblem{at, std::move(message)};
  }
  bool starts(std::size_t at, std::string_view what) const {
    return s_.compare(at, what.size(), what) == 0;
  }
  // Moves i_ to the last byte of `end` (or the end of the text), counting lines.
  void skip_to(std::string_view end) {
    const auto at = s_.find(end, i_);
    const std::size_t stop = at == std::string_view::npos ? s_.size() : at + end.size();
    line_ += count_lines(s_, i_, stop);
    i_ = stop - 1;
  }
  // libxml2 decodes a declared encoding (UTF-7, EBCDIC, …) before it parses: markup this byte
  // scan cannot see. Only UTF-8 and its subset US-ASCII are read.
  void declared_encoding() {
    const auto end = s_.find("?>", i_);
    const std::string_view decl = s_.substr(i_, end == std::string_view::npos ? s_.npos : end - i_);
    const auto key = decl.find("encoding");
    if (key == std::string_view::npos) return;
    std::size_t j = key + 8;
    while (j < decl.size() && (is_space(decl[j]) || decl[j] == '=')) ++j;
    if (j >= decl.size() || (decl[j] != '"' && decl[j] != '\'')) return;  // libxml2 says so
    const char quote = decl[j++];
    const auto close = decl.find(quote, j);
    std::string name(decl.substr(j, close == std::string_view::npos ? decl.npos : close - j));
    for (char& ch : name) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    if (name != "utf-8" && name != "utf8" && name != "us-ascii" && name != "ascii")
      fail(line_, "encoding '" + name + "' is not supported: save the document as UTF-8");
  }
  void skip_space(std::size_t& j) {
    while (j < s_.size() && is_space(s_[j])) {
      if (s_[j] == '\n') ++line_;
      ++j;
    }
  }
  std::string_view name_at(std::size_t& j) const {
    const std::size_t start = j;
    while (j < s_.size() && !is_space(s_[j]) && s_[j] != '>' && s_[j] != '/' && s_[j] != '=' &&
           s_[j] != '"' && s_[j] != '\'' && s_[j] != '[' && s_[j] != ';' && s_[j] != '%')
      ++j;
    return s_.substr(start, j - start);
  }

  void markup() {
    if (starts(i_, "<!--")) {
      skip_to("-->");
    } else if (starts(i_, "<?")) {
      if (starts(i_, "<?xml") && i_ + 5 < s_.size() && is_space(s_[i_ + 5])) declared_encoding();
      skip_to("?>");
    } else if (starts(i_, "<![CDATA[")) {
      skip_to("]]>");
    } else if (starts(i_, "<!DOCTYPE")) {
      doctype();
    } else if (s_[i_ + 1] == '!') {
      skip_to(">");
    } else if (s_[i_ + 1] == '/') {
      if (depth_ > 0) --depth_;
      skip_to(">");
    } else {
      start_tag();
    }
  }

  // `&name;` at `at` in content, an attribute value or an entity value: adds its expansion.
  void reference(std::size_t at) {
    std::size_t j = at + 1;
    if (j < s_.size() && s_[j] == '#') return;  // character reference: one character
    const std::string_view name = name_at(j);
    if (j >= s_.size() || s_[j] != ';' || name.empty()) return;  // not a reference: XML error
    if (name == "lt" || name == "gt" || name == "amp" || name == "apos" || name == "quot") return;
    auto it = entities_.find(name);
    if (it == entities_.end()) return;  // undefined: libxml2 reports it
    total_ += expansion(it->second, 0);
    if (total_ > max_expansion_)
      fail(line_, "entity references expand to more than " + std::to_string(max_expansion_) +
                      " bytes (an entity expansion attack?); refused");
  }

  // Size of an entity's replacement text with the entities it uses expanded, saturating.
  std::size_t expansion(Entity& e, int depth) {
    if (e.state == Entity::Done) return e.expanded;
    if (e.state == Entity::Computing || depth > 64) {
      fail(line_, "an entity refers to itself");
      return max_expansion_ + 1;
    }
    e.state = Entity::Computing;
    std::size_t size = 0;
    const std::string_view v = e.value;
    for (std::size_t k = 0; k < v.size() && size <= max_expansion_; ++k) {
      if (v[k] != '&') {
        ++size;
        continue;
      }
      const auto semi = v.find(';', k);
      if (semi == std::string_view::npos) break;
      const std::string_view name = v.substr(k + 1, semi - k - 1);
      auto it = entities_.find(name);
      size += it == entities_.end() ? 1 : expansion(it->second, depth + 1);
      k = semi;
    }
    e.expanded = std::min(size, max_expansion_ + 1);
    e.state = Entity::Done;
    return e.expanded;
  }

  // A quoted literal starting at j (the quote); returns its content and moves j past it.
  std::string_view quoted(std::size_t& j, bool count_references) {
    const char q = s_[j];
    const std::size_t start = ++j;
    while (j < s_.size() && s_[j] != q) {
      if (s_[j] == '\n') ++line_;
      if (count_references && s_[j] == '&') reference(j);
      ++j;
    }
    const std::string_view v = s_.substr(start, j - start);
    if (j < s_.size()) ++j;
    return v;
  }

  void start_tag() {
    std::size_t j = i_ + 1;
    (void)name_at(j);
    bool self_closing = false;
    while (j < s_.size() && !problem_) {
      skip_space(j);
      if (j >= s_.size()) break;
      if (s_[j] == '>') break;
      if (s_[j] == '/') {
        self_closing = j + 1 < s_.size() && s_[j + 1] == '>';
        ++j;
        continue;
      }
      const std::size_t name_start = j;
      const std::string_view name = name_at(j);
      if (j == name_start) {  // stray character: the parser will report it
        if (s_[j] == '"' || s_[j] == '\'')
          (void)quoted(j, false);
        else
          ++j;
        continue;
      }
      skip_space(j);
      if (j >= s_.size() || s_[j] != '=') continue;
      ++j;
      skip_space(j);
      if (j >= s_.size() || (s_[j] != '"' && s_[j] != '\'')) continue;
      const unsigned value_line = line_;
      const std::string_view value = quoted(j, true);
      attribute(name, value, value_line);
    }
    i_ = j < s_.size() ? j : s_.size() - 1;
    if (!self_closing && ++depth_ > max_depth_)
      fail(line_, "XML nesting deeper than " + std::to_string(max_depth_) + " levels");
  }

  void attribute(std::string_view name, std::string_view value, unsigned at) {
    if (name == "xml:lang") {
      if (value.find('&') != std::string_view::npos)
        fail(at, "xml:lang=\"" + std::string(value.substr(0, 80)) +
                     "\": a language tag must be written out, not built from references");
      else if (!value.empty())
        if (auto bad = language_tag_problem(value); !bad.empty()) fail(at, "xml:lang: " + bad);
    } else if (name == "xmlns:rdf" && value != vocab::rdf) {
      fail(at, "the rdf: prefix is bound to <" + std::string(value.substr(0, 200)) +
                   ">, not to the RDF namespace <" + std::string(vocab::rdf) + ">");
    }
  }

  // <!DOCTYPE name [SYSTEM "x" | PUBLIC "p" "x"] [ [ internal subset ] ] >
  void doctype() {
    std::size_t j = i_ + 9;
    skip_space(j);
    (void)name_at(j);
    skip_space(j);
    // An external DTD subset is never read (raptor does not load it and our libxml2 entity
    // loader refuses everything), so it is harmless and allowed.
    while (j < s_.size() && s_[j] != '[' && s_[j] != '>') {
      if (s_[j] == '"' || s_[j] == '\'')
        (void)quoted(j, false);
      else if (s_[j] == '\n')
        ++line_, ++j;
      else
        ++j;
    }
    if (j < s_.size() && s_[j] == '[') {
      ++j;
      internal_subset(j);
      skip_space(j);
      while (j < s_.size() && s_[j] != '>') ++j;
    }
    i_ = j < s_.size() ? j : s_.size() - 1;
  }

  void internal_subset(std::size_t& j) {
    while (j < s_.size() && !problem_) {
      const char c = s_[j];
      if (c == ']') {
        ++j;
        return;
      }
      if (c == '\n') {
        ++line_;
        ++j;
      } else if (c == '%') {
        fail(line_,
             "parameter entity reference in the DOCTYPE: refused (Airet never loads "
             "external or parameter entities)");
      } else if (c == '<' && s_.compare(j, 4, "<!--") == 0) {
        const auto end = s_.find("-->", j);
        const std::size_t stop = end == std::string_view::npos ? s_.size() : end + 3;
        line_ += count_lines(s_, j, stop);
        j = stop;
      } else if (c == '<' && s_.compare(j, 2, "<?") == 0) {
        const auto end = s_.find("?>", j);
        const std::size_t stop = end == std::string_view::npos ? s_.size() : end + 2;
        line_ += count_lines(s_, j, stop);
        j = stop;
      } else if (c == '<' && s_.compare(j, 8, "<!ENTITY") == 0) {
        entity_declaration(j);
      } else if (c == '<' && s_.compare(j, 2, "<!") == 0) {
        // ELEMENT, ATTLIST, NOTATION: up to the '>' outside quotes
        ++j;
        while (j < s_.size() && s_[j] != '>') {
          if (s_[j] == '"' || s_[j] == '\'')
            (void)quoted(j, false);
          else if (s_[j++] == '\n')
            ++line_;
        }
        if (j < s_.size()) ++j;
      } else {
        ++j;
      }
    }
  }

  void entity_declaration(std::size_t& j) {
    const unsigned at = line_;
    j += 8;
    skip_space(j);
    if (j < s_.size() && s_[j] == '%') {
      fail(at,
           "parameter entity declaration (<!ENTITY % ...>): refused (Airet never loads "
           "external or parameter entities)");
      return;
    }
    const std::string name(name_at(j));
    skip_space(j);
    if (s_.compare(j, 6, "SYSTEM") == 0 || s_.compare(j, 6, "PUBLIC") == 0) {
      fail(at, "external entity '" + name +
                   "' (SYSTEM/PUBLIC): refused (Airet never opens a file or URL named inside "
                   "a document)");
      return;
    }
    if (j >= s_.size() || (s_[j] != '"' && s_[j] != '\'')) return;  // malformed: libxml2 says so
    const std::string_view value = quoted(j, false);
    // Markup inside an entity value would be parsed where the entity is used, out of sight of
    // this scan (a long xml:lang, deep nesting): refused.
    if (value.find('<') != std::string_view::npos) {
      fail(at, "entity '" + name + "' holds markup ('<') in its value: refused");
      return;
    }
    // A character reference to '&', '<' or '%' would make markup appear after declaration and
    // hide references from the expansion count.
    for (std::size_t k = value.find("&#"); k != std::string_view::npos;
         k = value.find("&#", k + 2)) {
      const bool hex = k + 2 < value.size() && (value[k + 2] == 'x' || value[k + 2] == 'X');
      unsigned long code = 0;
      for (std::size_t d = k + (hex ? 3 : 2); d < value.size() && value[d] != ';'; ++d) {
        const char ch = value[d];
        const int digit = is_digit(ch)                    ? ch - '0'
                          : hex && ch >= 'a' && ch <= 'f' ? ch - 'a' + 10
                          : hex && ch >= 'A' && ch <= 'F' ? ch - 'A' + 10
                                                          : -1;
        if (digit < 0 || code > 0x10FFFF) break;
        code = code * (hex ? 16 : 10) + static_cast<unsigned long>(digit);
      }
      if (code == '&' || code == '<' || code == '%') {
        fail(at, "entity '" + name +
                     "' uses a character reference to '&', '<' or '%' in its "
                     "value: refused");
        return;
      }
    }
    entities_.try_emplace(name, Entity{value});
    while (j < s_.size() && s_[j] != '>') {
      if (s_[j++] == '\n') ++line_;
    }
    if (j < s_.size()) ++j;
  }

  struct ViewHash {
    using is_transparent = void;
    std::size_t operator()(std::string_view v) const noexcept {
      return std::hash<std::string_view>{}(v);
    }
  };

  std::string_view s_;
  std::size_t max_depth_;
  std::size_t max_expansion_;
  std::size_t i_ = 0;
  unsigned line_ = 1;
  std::size_t depth_ = 0;
  std::size_t total_ = 0;
  std::unordered_map<std::string, Entity, ViewHash, std::equal_to<>> entities_;
  std::optional<PrescanProblem> problem_;
};

// ---- N-Triples ------------------------------------------------------------------------------

// One term at s[j]; returns false (and a message) when it is not an N-Triples term.
bool ntriples_term(std::string_view s, std::size_t& j, bool literal_allowed, bool blank_allowed,
                   std::string& message) {
  const std::size_t start = j;
  if (s[j] == '<') {
    const auto end = s.find_first_of(">\n", j);
    if (end == std::string_view::npos || s[end] != '>') {
      message = "unterminated <IRI>";
      return false;
    }
    j = end + 1;
    return true;
  }
  if (blank_allowed && s.compare(j, 2, "_:") == 0) {
    j += 2;
    while (j < s.size() && !is_space(s[j]) && s[j] != '<' && s[j] != '"') ++j;
    while (j > start + 2 && s[j - 1] == '.') --j;  // a label never ends with '.'
    return true;
  }
  if (literal_allowed && s[j] == '"') {
    ++j;
    while (j < s.size() && s[j] != '"' && s[j] != '\n') j += s[j] == '\\' ? 2 : 1;
    if (j >= s.size() || s[j] != '"') {
      message = "unterminated string (N-Triples literals are on one line)";
      return false;
    }
    ++j;
    if (j < s.size() && s[j] == '@') {
      ++j;
      while (j < s.size() && (is_alpha(s[j]) || is_digit(s[j]) || s[j] == '-')) ++j;
    } else if (s.compare(j, 3, "^^<") == 0) {
      ++j;
      return ntriples_term(s, ++j, false, false, message);
    }
    return true;
  }
  std::size_t end = j;
  while (end < s.size() && !is_space(s[end])) ++end;
  const std::string token(s.substr(j, std::min<std::size_t>(end - j, 60)));
  if (token == "a")
    message = "'a' is Turtle, not N-Triples: write <" + std::string(vocab::rdf) + "type>";
  else if (token.find(':') != std::string::npos && token[0] != '"')
    message = "prefixed name '" + token + "' is Turtle, not N-Triples: write the full <IRI>";
  else if (token[0] == '@' || token == "PREFIX" || token == "BASE" || token == "prefix")
    message = "directive '" + token + "' is Turtle, not N-Triples";
  else
    message = std::string("expected ") + (blank_allowed ? "<IRI> or _:blank" : "<IRI>") +
              (literal_allowed ? " or \"literal\"" : "") + ", found '" + token + "'";
  return false;
}

}  // namespace

std::optional<PrescanProblem> prescan_xml(std::string_view text, std::size_t max_depth,
                                          std::size_t max_expansion_bytes) {
  return XmlScan(text, max_depth, max_expansion_bytes).run();
}

std::optional<PrescanProblem> prescan_turtle(std::string_view s, std::size_t max_depth,
                                             std::vector<std::size_t>* quotes_to_escape) {
  std::size_t depth = 0;
  unsigned line = 1;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (c == '\n') {
      ++line;
    } else if (c == '\0') {
      return PrescanProblem{line, "NUL byte in the file"};
    } else if (c == '#') {
      while (i + 1 < s.size() && s[i + 1] != '\n') ++i;
    } else if (c == '<') {
      while (i + 1 < s.size() && s[i + 1] != '>' && s[i + 1] != '\n') ++i;
    } else if (c == '"' || c == '\'') {
      const bool long_string = i + 2 < s.size() && s[i + 1] == c && s[i + 2] == c;
      if (long_string) {
        i += 3;
        while (i < s.size() && !(s[i] == c && i + 2 < s.size() && s[i + 1] == c && s[i + 2] == c)) {
          if (s[i] == '\\') {
            ++i;
          } else if (s[i] == c && i + 1 < s.size() &&
                     (s[i + 1] == '\\' ||
                      (s[i + 1] == c && i + 2 < s.size() && s[i + 2] == '\\'))) {
            // serd 0.30.16 misreads an escape right after a bare quote in a long string
            quotes_to_escape->push_back(i);
            if (s[i + 1] == c) quotes_to_escape->push_back(++i);
          }
          if (i < s.size() && s[i] == '\n') ++line;
          if (i < s.size() && s[i] == '\0') return PrescanProblem{line, "NUL byte in the file"};
          ++i;
        }
        i += 2;
      } else {
        ++i;
        while (i < s.size() && s[i] != c && s[i] != '\n') {
          if (s[i] == '\\') ++i;
          ++i;
        }
      }
    } else if (c == '[' || c == '(') {
      if (++depth > max_depth)
        return PrescanProblem{line, "nesting deeper than " + std::to_string(max_depth) + " levels"};
    } else if ((c == ']' || c == ')') && depth > 0) {
      --depth;
    }
  }
  return std::nullopt;
}

std::optional<PrescanProblem> prescan_ntriples(std::string_view s) {
  unsigned line = 0;
  std::size_t j = 0;
  std::string message;
  while (j < s.size()) {
    ++line;
    auto skip_blanks = [&] {
      while (j < s.size() && (s[j] == ' ' || s[j] == '\t' || s[j] == '\r')) ++j;
    };
    auto at_line_end = [&] { return j >= s.size() || s[j] == '\n' || s[j] == '#'; };
    auto next_line = [&] {
      const auto nl = s.find('\n', j);
      j = nl == std::string_view::npos ? s.size() : nl + 1;
    };
    skip_blanks();
    if (at_line_end()) {
      next_line();
      continue;
    }
    const char* roles[] = {"subject", "predicate", "object"};
    for (int k = 0; k < 3; ++k) {
      skip_blanks();
      if (at_line_end())
        return PrescanProblem{line, std::string("the triple ends before its ") + roles[k] +
                                        " (N-Triples: one whole triple per line)"};
      if (s[j] == '\0') return PrescanProblem{line, "NUL byte in the file"};
      if (!ntriples_term(s, j, k == 2, k != 1, message))
        return PrescanProblem{line, std::string(roles[k]) + ": " + message};
    }
    skip_blanks();
    if (j >= s.size() || s[j] != '.')
      return PrescanProblem{line,
                            "expected '.' after the object (N-Triples: one triple per "
                            "line, ending with '.')"};
    ++j;
    skip_blanks();
    if (!at_line_end())
      return PrescanProblem{line, "more after the '.' (N-Triples: one triple per line)"};
    next_line();
  }
  return std::nullopt;
}

std::string unsupported_syntax(std::string_view text) {
  std::size_t i = 0;
  // skip a BOM, white space and '#' comments (functional syntax has the same comments as Turtle)
  if (text.substr(0, 3) == "\xEF\xBB\xBF") i = 3;
  for (;;) {
    while (i < text.size() && is_space(text[i])) ++i;
    if (i < text.size() && text[i] == '#') {
      while (i < text.size() && text[i] != '\n') ++i;
      continue;
    }
    break;
  }
  const std::string_view rest = text.substr(i);
  auto keyword = [&](std::string_view word, char after) {
    if (rest.substr(0, word.size()) != word) return false;
    std::size_t k = word.size();
    while (k < rest.size() && (rest[k] == ' ' || rest[k] == '\t')) ++k;
    return k < rest.size() && rest[k] == after;
  };
  if (keyword("Prefix", '(') || keyword("Ontology", '(') || keyword("Import", '('))
    return "OWL functional syntax is not supported; save as RDF/XML or Turtle";
  if ((rest.substr(0, 7) == "Prefix:" || rest.substr(0, 9) == "Ontology:") &&
      (rest.substr(0, 9) == "Ontology:" || text.find("\nOntology:") != std::string_view::npos))
    return "OWL Manchester syntax is not supported; save as RDF/XML or Turtle";
  return {};
}

std::string utf8_problem(std::string_view bytes) {
  const auto* p = reinterpret_cast<const unsigned char*>(bytes.data());
  const std::size_t n = bytes.size();
  std::size_t i = 0;
  while (i < n) {
    // ASCII fast path, 8 bytes at a time
    while (i + 8 <= n) {
      std::uint64_t w;
      std::copy(p + i, p + i + 8, reinterpret_cast<unsigned char*>(&w));
      if (w & 0x8080808080808080ULL) break;
      i += 8;
    }
    if (i >= n) break;
    const unsigned char c = p[i];
    if (c < 0x80) {
      ++i;
      continue;
    }
    std::size_t len = 0;
    std::uint32_t cp = 0;
    if (c >= 0xC2 && c <= 0xDF) {
      len = 2, cp = c & 0x1F;
    } else if (c >= 0xE0 && c <= 0xEF) {
      len = 3, cp = c & 0x0F;
    } else if (c >= 0xF0 && c <= 0xF4) {
      len = 4, cp = c & 0x07;
    } else {
      return c == 0xC0 || c == 0xC1 ? "overlong UTF-8 sequence"
             : c >= 0xF5            ? "UTF-8 sequence past U+10FFFF"
                                    : "invalid UTF-8 byte";
    }
    if (i + len > n) return "truncated UTF-8 sequence";
    for (std::size_t k = 1; k < len; ++k) {
      if ((p[i + k] & 0xC0) != 0x80) return "invalid UTF-8 continuation byte";
      cp = (cp << 6) | (p[i + k] & 0x3F);
    }
    if ((len == 3 && cp < 0x800) || (len == 4 && cp < 0x10000)) return "overlong UTF-8 sequence";
    if (cp >= 0xD800 && cp <= 0xDFFF) return "UTF-16 surrogate encoded in UTF-8";
    if (cp > 0x10FFFF) return "UTF-8 sequence past U+10FFFF";
    i += len;
  }
  return {};
}

std::string language_tag_problem(std::string_view tag) {
  const std::string shown(tag.substr(0, 40));
  const std::string ellipsis = tag.size() > 40 ? "..." : "";
  if (tag.size() > kMaxLanguageTag)
    return "language tag '" + shown + ellipsis + "' has " + std::to_string(tag.size()) +
           " characters; BCP 47 tags are short (at most " + std::to_string(kMaxLanguageTag) +
           " accepted)";
  std::size_t subtag = 0;
  bool first = true;
  for (std::size_t i = 0; i <= tag.size(); ++i) {
    if (i == tag.size() || tag[i] == '-') {
      if (subtag == 0 || subtag > 8) return "'" + shown + "' is not a BCP 47 language tag";
      subtag = 0;
      first = false;
      continue;
    }
    if (!(is_alpha(tag[i]) || (!first && is_digit(tag[i]))))
      return "'" + shown + ellipsis + "' is not a BCP 47 language tag";
    ++subtag;
  }
  return {};
}

}  // namespace airet::knowledge::detail
