// Lexer, parser and evaluator of the BehaviorTree.CPP scripting language. The grammar follows
// BT.CPP 4.10 (lowest binding first): statement list `;` > assignment (non-associative) >
// ternary > `||`/`&&` (same level, left) > chained comparison > one operand group, either
// math (`..` < `+ -` < `* /` < prefix `-`) or bitwise (`| ^` < `&` < prefix `~ !`); mixing the
// two groups needs parentheses. Arithmetic results are doubles, as in BT.CPP.
#include "airet/bt/script.hpp"

#include <cmath>
#include <limits>

namespace airet::bt {
namespace {

enum class Tok {
  End,
  Int,
  Real,
  String,
  Name,
  True,
  False,
  LParen,
  RParen,
  Semicolon,
  Question,
  Colon,
  AssignCreate,
  Assign,
  PlusEq,
  MinusEq,
  TimesEq,
  DivEq,
  Eq,
  Ne,
  Lt,
  Le,
  Gt,
  Ge,
  AndAnd,
  OrOr,
  Amp,
  Pipe,
  Caret,
  Tilde,
  Bang,
  Plus,
  Minus,
  Star,
  Slash,
  Concat
};

struct Token {
  Tok kind;
  std::string text;
  size_t pos;
  int64_t i = 0;
  double d = 0;
};

class ParseError : public std::runtime_error {
 public:
  ParseError(size_t pos, const std::string& what)
      : std::runtime_error("column " + std::to_string(pos + 1) + ": " + what) {}
};

std::vector<Token> lex(std::string_view s) {
  std::vector<Token> out;
  size_t i = 0;
  auto isAlpha = [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
  };
  auto isDigit = [](char c) { return c >= '0' && c <= '9'; };
  while (i < s.size()) {
    const char c = s[i];
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
      ++i;
      continue;
    }
    if (c == '\\' && i + 1 < s.size() && (s[i + 1] == '\n' || s[i + 1] == '\r')) {
      i += 2;
      continue;
    }
    const size_t start = i;
    if (isAlpha(c) || c == '@') {
      ++i;
      while (i < s.size() && (isAlpha(s[i]) || isDigit(s[i]))) ++i;
      std::string name(s.substr(start, i - start));
      if (name == "@") throw ParseError(start, "expected a name after '@'");
      Tok kind = name == "true" ? Tok::True : name == "false" ? Tok::False : Tok::Name;
      out.push_back({kind, name, start});
      continue;
    }
    if (isDigit(c)) {
      if (c == '0' && i + 1 < s.size() && (s[i + 1] == 'x' || s[i + 1] == 'X')) {
        i += 2;
        const size_t hs = i;
        while (i < s.size() && std::isxdigit(static_cast<unsigned char>(s[i]))) ++i;
        if (hs == i) throw ParseError(start, "invalid hexadecimal literal");
        Token t{Tok::Int, std::string(s.substr(start, i - start)), start};
        try {
          t.i = static_cast<int64_t>(std::stoull(std::string(s.substr(hs, i - hs)), nullptr, 16));
        } catch (const std::exception&) {
          throw ParseError(start, "integer literal out of range");
        }
        if (i < s.size() && (isAlpha(s[i]) || s[i] == '.'))
          throw ParseError(i, "invalid suffix on integer literal");
        out.push_back(t);
        continue;
      }
      while (i < s.size() && isDigit(s[i])) ++i;
      bool real = false;
      if (i + 1 < s.size() && s[i] == '.' && isDigit(s[i + 1])) {
        real = true;
        ++i;
        while (i < s.size() && isDigit(s[i])) ++i;
      }
      if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
        size_t j = i + 1;
        if (j < s.size() && (s[j] == '+' || s[j] == '-')) ++j;
        if (j < s.size() && isDigit(s[j])) {
          real = true;
          i = j;
          while (i < s.size() && isDigit(s[i])) ++i;
        }
      }
      if (i < s.size() &&
          (isAlpha(s[i]) || (s[i] == '.' && !(i + 1 < s.size() && s[i + 1] == '.'))))
        throw ParseError(
            i, std::string("invalid suffix on ") + (real ? "double" : "integer") + " literal");
      Token t{real ? Tok::Real : Tok::Int, std::string(s.substr(start, i - start)), start};
      try {
        if (real)
          t.d = std::stod(t.text);
        else
          t.i = std::stoll(t.text);
      } catch (const std::exception&) {
        throw ParseError(start, "number literal out of range");
      }
      out.push_back(t);
      continue;
    }
    if (c == '\'' || c == '"') {
      ++i;
      while (i < s.size() && s[i] != c) ++i;
      if (i >= s.size()) throw ParseError(start, "unterminated string literal");
      out.push_back({Tok::String, std::string(s.substr(start + 1, i - start - 1)), start});
      ++i;
      continue;
    }
    auto two = [&](const char* op) { return s.substr(i, 2) == op; };
    struct Op {
      const char* text;
      Tok kind;
    };
    static const Op ops2[] = {{":=", Tok::AssignCreate}, {"+=", Tok::PlusEq}, {"-=", Tok::MinusEq},
                              {"*=", Tok::TimesEq},      {"/=", Tok::DivEq},  {"==", Tok::Eq},
                              {"!=", Tok::Ne},           {"<=", Tok::Le},     {">=", Tok::Ge},
                              {"&&", Tok::AndAnd},       {"||", Tok::OrOr},   {"..", Tok::Concat}};
    bool matched = false;
    for (const auto& op : ops2) {
      if (two(op.text)) {
        out.push_back({op.kind, op.text, start});
        i += 2;
        matched = true;
        break;
      }
    }
    if (matched) continue;
    Tok kind;
    switch (c) {
      case '(':
        kind = Tok::LParen;
        break;
      case ')':
        kind = Tok::RParen;
        break;
      case ';':
        kind = Tok::Semicolon;
        break;
      case '?':
        kind = Tok::Question;
        break;
      case ':':
        kind = Tok::Colon;
        break;
      case '=':
        kind = Tok::Assign;
        break;
      case '<':
        kind = Tok::Lt;
        break;
      case '>':
        kind = Tok::Gt;
        break;
      case '&':
        kind = Tok::Amp;
        break;
      case '|':
        kind = Tok::Pipe;
        break;
      case '^':
        kind = Tok::Caret;
        break;
      case '~':
        kind = Tok::Tilde;
        break;
      case '!':
        kind = Tok::Bang;
        break;
      case '+':
        kind = Tok::Plus;
        break;
      case '-':
        kind = Tok::Minus;
        break;
      case '*':
        kind = Tok::Star;
        break;
      case '/':
        kind = Tok::Slash;
        break;
      default:
        throw ParseError(start, std::string("unexpected character '") + c + "'");
    }
    out.push_back({kind, std::string(1, c), start});
    ++i;
  }
  out.push_back({Tok::End, "", s.size()});
  return out;
}

// ----- AST -----
struct Expr {
  virtual ~Expr() = default;
  virtual Any eval(ScriptEnvironment& env) const = 0;
};
using ExprPtr = std::shared_ptr<Expr>;

std::string notInit(const char* side, const std::string& op) {
  return std::string("The ") + side + " operand of the operator [" + op + "] is not initialized";
}

double stringToDouble(const Any& v, const ScriptEnvironment& env) {
  const auto s = v.cast<std::string>();
  if (s == "true") return 1.0;
  if (s == "false") return 0.0;
  if (env.enums) {
    if (auto it = env.enums->find(s); it != env.enums->end()) return it->second;
  }
  return v.cast<double>();
}

struct Literal : Expr {
  Any value;
  explicit Literal(Any v) : value(std::move(v)) {}
  Any eval(ScriptEnvironment&) const override { return value; }
};

struct Name : Expr {
  std::string name;
  explicit Name(std::string n) : name(std::move(n)) {}
  Any eval(ScriptEnvironment& env) const override {
    if (env.enums) {
      if (auto it = env.enums->find(name); it != env.enums->end())
        return Any(static_cast<double>(it->second));
    }
    auto entry = env.vars ? env.vars->getEntry(name) : nullptr;
    if (!entry) throw RuntimeError("Variable not found: " + name);
    std::scoped_lock lock(entry->mutex);
    return entry->value;
  }
};

struct Unary : Expr {
  Tok op;
  ExprPtr rhs;
  Unary(Tok o, ExprPtr r) : op(o), rhs(std::move(r)) {}
  Any eval(ScriptEnvironment& env) const override {
    Any v = rhs->eval(env);
    if (v.isNumber()) {
      const double rv = v.cast<double>();
      if (op == Tok::Minus) return Any(-rv);
      if (op == Tok::Tilde) {
        if (rv > static_cast<double>(std::numeric_limits<int64_t>::max()) ||
            rv < static_cast<double>(std::numeric_limits<int64_t>::min()))
          throw RuntimeError("Number out of range for bitwise operation");
        return Any(static_cast<double>(~static_cast<int64_t>(rv)));
      }
      return Any(static_cast<double>(!static_cast<bool>(rv)));
    }
    if (v.isString()) throw RuntimeError("Invalid operator for std::string");
    throw RuntimeError("ExprUnaryArithmetic: undefined");
  }
};

const char* opText(Tok op) {
  switch (op) {
    case Tok::Plus:
      return "+";
    case Tok::Minus:
      return "-";
    case Tok::Star:
      return "*";
    case Tok::Slash:
      return "/";
    case Tok::Concat:
      return "..";
    case Tok::Amp:
      return "&";
    case Tok::Pipe:
      return "|";
    case Tok::Caret:
      return "^";
    case Tok::AndAnd:
      return "&&";
    case Tok::OrOr:
      return "||";
    case Tok::Eq:
      return "==";
    case Tok::Ne:
      return "!=";
    case Tok::Lt:
      return "<";
    case Tok::Le:
      return "<=";
    case Tok::Gt:
      return ">";
    case Tok::Ge:
      return ">=";
    case Tok::AssignCreate:
      return ":=";
    case Tok::Assign:
      return "=";
    case Tok::PlusEq:
      return "+=";
    case Tok::MinusEq:
      return "-=";
    case Tok::TimesEq:
      return "*=";
    case Tok::DivEq:
      return "/=";
    default:
      return "?";
  }
}

struct Binary : Expr {
  Tok op;
  ExprPtr lhs, rhs;
  Binary(ExprPtr l, Tok o, ExprPtr r) : op(o), lhs(std::move(l)), rhs(std::move(r)) {}
  Any eval(ScriptEnvironment& env) const override {
    Any l = lhs->eval(env);
    Any r = rhs->eval(env);
    if (l.empty()) throw RuntimeError(notInit("left", opText(op)));
    if (r.empty()) throw RuntimeError(notInit("right", opText(op)));
    if (l.isNumber() && r.isNumber()) {
      const double lv = l.cast<double>(), rv = r.cast<double>();
      switch (op) {
        case Tok::Plus:
          return Any(lv + rv);
        case Tok::Minus:
          return Any(lv - rv);
        case Tok::Star:
          return Any(lv * rv);
        case Tok::Slash:
          return Any(lv / rv);
        case Tok::Amp:
        case Tok::Pipe:
        case Tok::Caret: {
          auto li = l.tryCast<int64_t>(), ri = r.tryCast<int64_t>();
          if (!li || !ri)
            throw RuntimeError(
                "Binary operators are not allowed if one of the operands is not an integer");
          if (op == Tok::Amp) return Any(static_cast<double>(li.value() & ri.value()));
          if (op == Tok::Pipe) return Any(static_cast<double>(li.value() | ri.value()));
          return Any(static_cast<double>(li.value() ^ ri.value()));
        }
        case Tok::AndAnd:
          return Any(static_cast<double>(lv != 0 && rv != 0));
        case Tok::OrOr:
          return Any(static_cast<double>(lv != 0 || rv != 0));
        default:
          break;
      }
      throw RuntimeError("Operation not permitted");
    }
    if (l.isString() && r.isString() && op == Tok::Plus)
      return Any(l.cast<std::string>() + r.cast<std::string>());
    if (op == Tok::Concat && (l.isString() || r.isString()) && (l.isString() || l.isNumber()) &&
        (r.isString() || r.isNumber()))
      return Any(l.cast<std::string>() + r.cast<std::string>());
    throw RuntimeError("Operation not permitted");
  }
};

struct Comparison : Expr {
  std::vector<Tok> ops;
  std::vector<ExprPtr> operands;
  template <class T>
  static bool holds(const T& lv, const T& rv, Tok op) {
    auto same = [&] {
      if constexpr (std::is_same_v<T, double>)
        return std::abs(lv - rv) <= static_cast<double>(std::numeric_limits<float>::epsilon());
      else
        return lv == rv;
    };
    switch (op) {
      case Tok::Eq:
        return same();
      case Tok::Ne:
        return !same();
      case Tok::Lt:
        return lv < rv;
      case Tok::Gt:
        return lv > rv;
      case Tok::Le:
        return lv <= rv;
      case Tok::Ge:
        return lv >= rv;
      default:
        return false;
    }
  }
  Any eval(ScriptEnvironment& env) const override {
    Any l = operands[0]->eval(env);
    for (size_t i = 0; i < ops.size(); ++i) {
      Any r = operands[i + 1]->eval(env);
      if (l.empty()) throw RuntimeError(notInit("left", opText(ops[i])));
      if (r.empty()) throw RuntimeError(notInit("right", opText(ops[i])));
      bool ok;
      if (l.isNumber() && r.isNumber())
        ok = holds(l.cast<double>(), r.cast<double>(), ops[i]);
      else if (l.isString() && r.isString())
        ok = holds(l.cast<std::string>(), r.cast<std::string>(), ops[i]);
      else if (l.isString() && r.isNumber())
        ok = holds(stringToDouble(l, env), r.cast<double>(), ops[i]);
      else if (l.isNumber() && r.isString())
        ok = holds(l.cast<double>(), stringToDouble(r, env), ops[i]);
      else
        throw RuntimeError("Can't mix different types in Comparison. Left operand [" +
                           typeName(l.type()) + "] right operand [" + typeName(r.type()) + "]");
      if (!ok) return Any(0.0);
      l = r;
    }
    return Any(1.0);
  }
};

struct Ternary : Expr {
  ExprPtr cond, then, otherwise;
  Ternary(ExprPtr c, ExprPtr t, ExprPtr e)
      : cond(std::move(c)), then(std::move(t)), otherwise(std::move(e)) {}
  Any eval(ScriptEnvironment& env) const override {
    const Any v = cond->eval(env);
    const bool valid = (v.isString() && !v.cast<std::string>().empty()) ||
                       (!v.isString() && v.cast<double>() != 0.0);
    return valid ? then->eval(env) : otherwise->eval(env);
  }
};

struct Assignment : Expr {
  std::string key;
  Tok op;
  ExprPtr rhs;
  Assignment(std::string k, Tok o, ExprPtr r) : key(std::move(k)), op(o), rhs(std::move(r)) {}
  Any eval(ScriptEnvironment& env) const override {
    auto entry = env.vars->getEntry(key);
    if (!entry) {
      if (op != Tok::AssignCreate)
        throw RuntimeError("The blackboard entry [" + key +
                           "] doesn't exist, yet.\nIf you want to create a new one, use the "
                           "operator [:=] instead of [=]");
      entry = env.vars->createEntry(key, PortInfo());
    }
    Any value = rhs->eval(env);
    if (value.empty()) throw RuntimeError(notInit("right", opText(op)));
    std::scoped_lock lock(entry->mutex);
    Any& dst = entry->value;
    auto bump = [&] {
      entry->sequence_id++;
      entry->stamp = std::chrono::steady_clock::now().time_since_epoch();
    };
    const std::string prefix =
        "Error assigning a value to entry [" + key + "] with type [" + typeName(dst.type()) + "]. ";
    if (op == Tok::AssignCreate || op == Tok::Assign) {
      if (dst.empty() && (entry->info.type() == typeid(AnyTypeAllowed) ||
                          entry->info.type() == typeid(std::string))) {
        // An entry declared as a string (e.g. Switch's variable) and never written takes the
        // value as it is, as BT.CPP's Any::copyInto does; readers convert it when they read it.
        dst = value;
      } else if (value.isString() && !dst.isString()) {
        const auto text = value.cast<std::string>();
        if (entry->info.converter()) {
          dst = entry->info.converter()(text);
        } else if (dst.isNumber()) {
          dst = Any(stringToDouble(value, env));
        } else {
          throw RuntimeError(prefix + "\nThe right operand is a string, can't convert to " +
                             typeName(dst.type()));
        }
      } else {
        try {
          if (dst.empty() && entry->info.isStronglyTyped() && value.isNumber() &&
              entry->info.converter()) {
            // typed but never written: convert the number to the declared type
            // A whole double (true, 1 < 2, 2 * 3) converts like the integer it holds.
            const double d = value.cast<double>();
            const bool whole = value.isIntegral() ||
                               (std::isfinite(d) && d == std::floor(d) && std::abs(d) < 9.0e15);
            Any typed = entry->info.converter()(
                whole ? std::to_string(value.isIntegral() ? value.cast<int64_t>()
                                                          : static_cast<int64_t>(d))
                      : std::to_string(d));
            value.copyInto(typed);
            dst = typed;
          } else {
            value.copyInto(dst);
          }
        } catch (const std::exception&) {
          throw RuntimeError(prefix + "\nThe right operand has type [" + typeName(value.type()) +
                             "] and can't be converted to [" + typeName(dst.type()) + "]");
        }
      }
      bump();
      return dst;
    }
    if (dst.empty()) throw RuntimeError(notInit("left", opText(op)));
    Any temp = dst;
    if (value.isNumber()) {
      if (!temp.isNumber())
        throw RuntimeError("This Assignment operator can't be used with a non-numeric type");
      const double lv = temp.cast<double>(), rv = value.cast<double>();
      switch (op) {
        case Tok::PlusEq:
          temp = Any(lv + rv);
          break;
        case Tok::MinusEq:
          temp = Any(lv - rv);
          break;
        case Tok::TimesEq:
          temp = Any(lv * rv);
          break;
        case Tok::DivEq:
          temp = Any(lv / rv);
          break;
        default:
          break;
      }
    } else if (value.isString()) {
      if (op != Tok::PlusEq) throw RuntimeError("Operator not supported for strings");
      temp = Any(temp.cast<std::string>() + value.cast<std::string>());
    }
    temp.copyInto(dst);
    bump();
    return dst;
  }
};

// ----- parser -----
class Parser {
 public:
  explicit Parser(std::vector<Token> tokens) : t_(std::move(tokens)) {}

  std::vector<ExprPtr> statements() {
    std::vector<ExprPtr> out;
    while (peek().kind != Tok::End) {
      if (peek().kind == Tok::Semicolon) {
        ++p_;
        continue;
      }
      out.push_back(expression());
      if (peek().kind == Tok::Semicolon)
        ++p_;
      else if (peek().kind != Tok::End)
        throw ParseError(peek().pos, "expected ';' or end of script, found '" + peek().text + "'");
    }
    return out;
  }

 private:
  const Token& peek() const { return t_[p_]; }
  const Token& next() { return t_[p_++]; }
  bool accept(Tok k) {
    if (peek().kind == k) {
      ++p_;
      return true;
    }
    return false;
  }

  ExprPtr expression() {
    const size_t start = peek().pos;
    ExprPtr lhs = conditional();
    const Tok k = peek().kind;
    if (k == Tok::AssignCreate || k == Tok::Assign || k == Tok::PlusEq || k == Tok::MinusEq ||
        k == Tok::TimesEq || k == Tok::DivEq) {
      auto* name = dynamic_cast<Name*>(lhs.get());
      if (!name) throw ParseError(start, "Assignment left operand not a blackboard entry");
      ++p_;
      ExprPtr rhs = conditional();
      const Tok after = peek().kind;
      if (after == Tok::AssignCreate || after == Tok::Assign || after == Tok::PlusEq ||
          after == Tok::MinusEq || after == Tok::TimesEq || after == Tok::DivEq)
        throw ParseError(peek().pos, "chained assignments are not allowed");
      return std::make_shared<Assignment>(name->name, k, rhs);
    }
    return lhs;
  }

  ExprPtr conditional() {
    ExprPtr cond = logical();
    if (accept(Tok::Question)) {
      ExprPtr then = expression();
      if (!accept(Tok::Colon)) throw ParseError(peek().pos, "expected ':' in conditional");
      ExprPtr otherwise = logical();
      if (peek().kind == Tok::Question)
        throw ParseError(peek().pos, "nested conditionals need parentheses");
      return std::make_shared<Ternary>(cond, then, otherwise);
    }
    return cond;
  }

  ExprPtr logical() {
    ExprPtr lhs = comparison();
    while (peek().kind == Tok::AndAnd || peek().kind == Tok::OrOr) {
      const Tok op = next().kind;
      lhs = std::make_shared<Binary>(lhs, op, comparison());
    }
    return lhs;
  }

  static bool isComparison(Tok k) {
    return k == Tok::Eq || k == Tok::Ne || k == Tok::Lt || k == Tok::Le || k == Tok::Gt ||
           k == Tok::Ge;
  }

  ExprPtr comparison() {
    ExprPtr first = operand();
    if (!isComparison(peek().kind)) return first;
    auto cmp = std::make_shared<Comparison>();
    cmp->operands.push_back(first);
    while (isComparison(peek().kind)) {
      cmp->ops.push_back(next().kind);
      cmp->operands.push_back(operand());
    }
    return cmp;
  }

  enum class Group { None, Math, Bit };
  static int precedence(Tok k, Group& g) {
    switch (k) {
      case Tok::Concat:
        g = Group::Math;
        return 1;
      case Tok::Plus:
      case Tok::Minus:
        g = Group::Math;
        return 2;
      case Tok::Star:
      case Tok::Slash:
        g = Group::Math;
        return 3;
      case Tok::Pipe:
      case Tok::Caret:
        g = Group::Bit;
        return 1;
      case Tok::Amp:
        g = Group::Bit;
        return 2;
      default:
        return 0;
    }
  }

  ExprPtr operand() {
    Group group = Group::None;
    ExprPtr lhs = unary(group);
    return climb(lhs, 1, group);
  }

  ExprPtr climb(ExprPtr lhs, int min_prec, Group& group) {
    for (;;) {
      Group g = Group::None;
      const int prec = precedence(peek().kind, g);
      if (prec == 0 || prec < min_prec) return lhs;
      if (group != Group::None && g != group)
        throw ParseError(peek().pos, "mixing arithmetic and bitwise operators needs parentheses");
      group = g;
      const Tok op = next().kind;
      ExprPtr rhs = unary(group);
      for (;;) {
        Group g2 = Group::None;
        const int p2 = precedence(peek().kind, g2);
        if (p2 <= prec) break;
        rhs = climb(rhs, p2, group);
      }
      lhs = std::make_shared<Binary>(lhs, op, rhs);
    }
  }

  ExprPtr unary(Group& group) {
    const Token& t = peek();
    if (t.kind == Tok::Minus) {
      if (group == Group::Bit)
        throw ParseError(t.pos, "mixing arithmetic and bitwise operators needs parentheses");
      group = Group::Math;
      ++p_;
      return std::make_shared<Unary>(Tok::Minus, atom());
    }
    if (t.kind == Tok::Tilde || t.kind == Tok::Bang) {
      if (group == Group::Math)
        throw ParseError(t.pos, "mixing arithmetic and bitwise operators needs parentheses");
      group = Group::Bit;
      ++p_;
      return std::make_shared<Unary>(t.kind, atom());
    }
    return atom();
  }

  ExprPtr atom() {
    const Token& t = next();
    switch (t.kind) {
      case Tok::LParen: {
        ExprPtr e = expression();
        if (!accept(Tok::RParen)) throw ParseError(peek().pos, "expected ')'");
        return e;
      }
      case Tok::True:  // BT.CPP stores booleans as doubles
        return std::make_shared<Literal>(Any(1.0));
      case Tok::False:
        return std::make_shared<Literal>(Any(0.0));
      case Tok::Name:
        return std::make_shared<Name>(t.text);
      case Tok::Int:
        return std::make_shared<Literal>(Any(t.i));
      case Tok::Real:
        return std::make_shared<Literal>(Any(t.d));
      case Tok::String:
        return std::make_shared<Literal>(Any(t.text));
      case Tok::End:
        throw ParseError(t.pos, "expected operand, found end of script");
      default:
        throw ParseError(t.pos, "expected operand, found '" + t.text + "'");
    }
  }

  std::vector<Token> t_;
  size_t p_ = 0;
};

}  // namespace

Expected<ScriptFunction> parseScript(std::string_view script) {
  try {
    Parser parser(lex(script));
    auto statements = parser.statements();
    if (statements.empty()) return Expected<ScriptFunction>::failure("column 1: empty script");
    ScriptFunction fn = [statements](ScriptEnvironment& env) {
      Any last;
      for (const auto& s : statements) last = s->eval(env);
      return last;
    };
    return fn;
  } catch (const ParseError& e) {
    return Expected<ScriptFunction>::failure(std::string("error in script \"") +
                                             std::string(script) + "\": " + e.what());
  }
}

Any runScript(std::string_view script, ScriptEnvironment& env) {
  auto fn = parseScript(script);
  if (!fn) throw RuntimeError(fn.error());
  return fn.value()(env);
}

bool scriptResultIsTrue(const Any& value) {
  if (value.empty()) throw RuntimeError("script result is empty");
  if (value.isString()) {
    const auto s = value.cast<std::string>();
    if (s == "true" || s == "1") return true;
    if (s == "false" || s == "0" || s.empty()) return false;
    throw RuntimeError("script result \"" + s + "\" is not a boolean");
  }
  return value.cast<bool>();
}

}  // namespace airet::bt
